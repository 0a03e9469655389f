#pragma once
// The depth-first stack of a BVH walk (docs/design.md §12), sized by the deepest tree the
// builder makes. A node's children are pushed far to near, so the nearest is popped first.
#include "bvh/bvh.hpp"

#include <cassert>

namespace lanecast::detail {

/// Entries a walk holds at most: below each node level above the deepest, the 7 siblings not
/// yet visited; at the deepest node, its 8 children.
inline constexpr int kBvhStackSize = (kBvhWidth - 1) * (kBvhMaxDepth - 1) + kBvhWidth;

/// `Entry` has a float `t`: the entry distance children are ordered by.
template <class Entry>
class BvhStack {
public:
    [[nodiscard]] bool empty() const noexcept { return top_ == 0; }
    Entry pop() noexcept { return items_[--top_]; }
    /// The entry pop() returns next (the stack is not empty).
    [[nodiscard]] const Entry& top() const noexcept { return items_[top_ - 1]; }
    void push(const Entry& e) noexcept {
        assert(top_ < kBvhStackSize);
        items_[top_++] = e;
    }
    /// Where the children of the node being expanded start.
    [[nodiscard]] int mark() const noexcept { return top_; }
    /// Pushes one child of that node, kept far to near among those pushed since `base` (an
    /// insertion: at most 8 children, nearly sorted already by the slab order).
    void push_by_distance(int base, const Entry& e) noexcept {
        assert(top_ < kBvhStackSize);
        int j = top_++;
        while (j > base && items_[j - 1].t < e.t) items_[j] = items_[j - 1], --j;
        items_[j] = e;
    }

private:
    Entry items_[kBvhStackSize];
    int top_ = 0;
};

}  // namespace lanecast::detail
