// Binned-SAH construction of the 8-wide BVH (Wald 2007, "On fast Construction of SAH-based
// Bounding Volume Hierarchies"): each node starts as one cluster of spheres and splits the
// cluster of largest surface area by the best of 16 centroid bins until it has 8 children.
// Primitives live in one array of records that the splits partition in place, so every pass
// is sequential; each bin keeps its box and centroid bounds, so a split yields both children's
// bounds without another pass. Above kMortonAbove spheres a cluster is split by Morton code
// instead (bvh_morton.hpp): no pass per split, and the boxes come up from the children.
#include "bvh/bvh.hpp"
#include "bvh/bvh_morton.hpp"

#include <algorithm>
#include <cassert>
#include <bit>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

namespace lanecast::detail {

namespace {

constexpr int kBins = 16;
// Beyond this depth clusters are split at their median: the tree depth stays logarithmic
// whatever the distribution, below kBvhMaxDepth, so the traversal's fixed stack cannot overflow.
constexpr int kSahDepth = 32;
static_assert(kSahDepth + 32 <= kBvhMaxDepth, "median levels below kSahDepth must fit the traversal stack");
// Larger ranges are split by Morton code. Below this the clusters' records (40 bytes each) fit
// in L2 and the binned-SAH passes over them are cheap; above it the passes stream from memory
// and took most of the build (about 50 % of a 10^6-sphere scene build before the Morton levels).
constexpr std::uint32_t kMortonAbove = 512;

struct Box {
    float lo[3] = {INFINITY, INFINITY, INFINITY};
    float hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    void grow(const Box& b) noexcept {
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], b.lo[a]), hi[a] = std::max(hi[a], b.hi[a]);
    }
    void grow(const BvhPrim& p) noexcept {
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p.lo[a]), hi[a] = std::max(hi[a], p.hi[a]);
    }
    void grow(const float* p) noexcept {
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    }
    [[nodiscard]] double area() const noexcept {
        const double x = double(hi[0]) - lo[0], y = double(hi[1]) - lo[1], z = double(hi[2]) - lo[2];
        return x < 0 ? 0.0 : x * y + y * z + z * x;
    }
};

using Prim = BvhPrim;

struct Cluster {
    std::uint32_t begin, end;
    Box box, centroids;
    [[nodiscard]] std::uint32_t size() const noexcept { return end - begin; }
};

class Builder {
public:
    Builder(std::vector<Prim>& prims, int leaf_max, Bvh& out) : leaf_max_(std::uint32_t(leaf_max)), out_(out), prims_(prims) {}

    void run() {
        out_.nodes.clear();
        out_.leaves = 0, out_.depth = 0;
        const auto n = std::uint32_t(prims_.size());
        if (n > kMortonAbove) codes_ = morton_sort(prims_);
        if (!codes_.empty() && codes_.front() != codes_.back())
            morton(0, n, 1);
        else
            node(bounds(0, n), 1);
        codes_ = {};
        assert(out_.depth <= kBvhMaxDepth);
        // The node count is known only now (about one per 40 spheres with 16-sphere leaves):
        // a reservation up front would have to assume the worst, n/4 nodes, 64 bytes a sphere.
        out_.nodes.shrink_to_fit();
    }

private:
    Cluster bounds(std::uint32_t begin, std::uint32_t end) const noexcept {
        Cluster c{begin, end, {}, {}};
        for (std::uint32_t k = begin; k < end; ++k) c.box.grow(prims_[k]), c.centroids.grow(prims_[k].c);
        return c;
    }

    // Splits `c` in two (both non-empty): the best binned SAH plane on the axis of largest
    // centroid extent, or the median position when the centroids coincide or the tree is deep.
    std::pair<Cluster, Cluster> split(const Cluster& c, int depth) {
        int axis = 0;
        // In double: the extent of finite float centroids can exceed float's range.
        auto extent_on = [&c](int a) { return double(c.centroids.hi[a]) - double(c.centroids.lo[a]); };
        for (int a = 1; a < 3; ++a)
            if (extent_on(a) > extent_on(axis)) axis = a;
        const double lo = c.centroids.lo[axis], extent = extent_on(axis);
        if (extent > 0 && depth <= kSahDepth) {
            const double scale = double(kBins) / extent;
            auto bin = [&](const Prim& p) { return std::min(kBins - 1, int((double(p.c[axis]) - lo) * scale)); };
            Box boxes[kBins], cents[kBins];
            std::uint32_t counts[kBins] = {};
            for (std::uint32_t k = c.begin; k < c.end; ++k) {
                const int b = bin(prims_[k]);
                boxes[b].grow(prims_[k]), cents[b].grow(prims_[k].c), counts[b] += 1;
            }
            double right_area[kBins];
            Box acc;
            for (int b = kBins - 1; b > 0; --b) acc.grow(boxes[b]), right_area[b] = acc.area();
            acc = Box{};
            double best = std::numeric_limits<double>::infinity();
            int best_bin = -1;
            std::uint32_t left = 0;
            for (int b = 1; b < kBins; ++b) {
                acc.grow(boxes[b - 1]), left += counts[b - 1];
                const double cost = acc.area() * left + right_area[b] * (c.size() - left);
                if (left > 0 && left < c.size() && cost < best) best = cost, best_bin = b;
            }
            if (best_bin > 0) {
                Cluster l{c.begin, c.begin, {}, {}}, r{0, c.end, {}, {}};
                for (int b = 0; b < kBins; ++b) {
                    Cluster& side = b < best_bin ? l : r;
                    side.box.grow(boxes[b]), side.centroids.grow(cents[b]);
                    if (b < best_bin) l.end += counts[b];
                }
                std::partition(prims_.begin() + c.begin, prims_.begin() + c.end,
                               [&](const Prim& p) { return bin(p) < best_bin; });
                r.begin = l.end;
                return {l, r};
            }
        }
        const std::uint32_t mid = c.begin + c.size() / 2;
        if (extent > 0)  // deep: a true median on the axis keeps both halves spatially apart
            std::nth_element(prims_.begin() + c.begin, prims_.begin() + mid, prims_.begin() + c.end,
                             [axis](const Prim& a, const Prim& b) { return a.c[axis] < b.c[axis]; });
        return {bounds(c.begin, mid), bounds(mid, c.end)};
    }

    // Builds the node for cluster `c` (more than leaf_max spheres) and returns its index:
    // binned SAH splits, the most worth splitting first.
    std::uint32_t node(const Cluster& c, int depth) {
        out_.depth = std::max(out_.depth, depth);
        Cluster kids[kBvhWidth] = {c};
        const int n = split_until_full(
            kids, [&](int pick, int count) {
                if (count > 1 && worth(kids[pick]).first == 0) return false;
                auto [a, b] = split(kids[pick], depth);
                kids[pick] = a, kids[count] = b;
                return true;
            },
            [&](const Cluster& k) { return k.size() > 1; },
            [&](const Cluster& a, const Cluster& b) { return worth(a) > worth(b); });
        return emit(n, [&](int k) {
            if (kids[k].size() <= leaf_max_) return Slot{kids[k].box, kids[k].begin, kids[k].size()};
            return Slot{kids[k].box, node(kids[k], depth + 1), 0};
        });
    }

    // Builds the node for spheres [begin, end) (more than kMortonAbove, not all of one Morton
    // code) and returns its index and box: the range is split where the highest bit that differs
    // among its codes changes, the largest range first, until the node has 8 children. Children
    // of at most kMortonAbove spheres, or of one code, are built by binned SAH.
    std::pair<std::uint32_t, Box> morton(std::uint32_t begin, std::uint32_t end, int depth) {
        out_.depth = std::max(out_.depth, depth);
        struct Range {
            std::uint32_t begin, end;
            [[nodiscard]] std::uint32_t size() const noexcept { return end - begin; }
        };
        auto splittable = [this](const Range& r) { return r.size() > leaf_max_ && codes_[r.begin] != codes_[r.end - 1]; };
        Range kids[kBvhWidth] = {{begin, end}};
        const int n = split_until_full(
            kids, [&](int pick, int count) {
                const Range r = kids[pick];
                const int bit = 31 - std::countl_zero(codes_[r.begin] ^ codes_[r.end - 1]);
                const auto mid = std::partition_point(codes_.begin() + r.begin, codes_.begin() + r.end,
                                                      [bit](std::uint32_t code) { return ((code >> bit) & 1u) == 0; });
                const auto m = std::uint32_t(mid - codes_.begin());
                kids[pick] = {r.begin, m}, kids[count] = {m, r.end};
                return true;
            },
            splittable, [](const Range& a, const Range& b) { return a.size() > b.size(); });
        Box box;
        const std::uint32_t self = emit(n, [&](int k) {
            Slot slot{};
            if (kids[k].size() > kMortonAbove && splittable(kids[k])) {
                std::tie(slot.first, slot.box) = morton(kids[k].begin, kids[k].end, depth + 1);
            } else {
                const Cluster c = bounds(kids[k].begin, kids[k].end);
                slot.box = c.box;
                if (c.size() <= leaf_max_)
                    slot.first = c.begin, slot.count = c.size();
                else
                    slot.first = node(c, depth + 1);
            }
            box.grow(slot.box);
            return slot;
        });
        return {self, box};
    }

    // One child of a node being emitted: its box, and a leaf's spheres [first, first + count)
    // or (count 0) the index of its node.
    struct Slot {
        Box box;
        std::uint32_t first = 0, count = 0;
    };

    // The node emitter both strategies share: appends a node of `n` children, child k given by
    // `child(k)`, which may build its subtree first (appending nodes, so the node is looked up
    // again after each call), and returns the node's index.
    template <class Child>
    std::uint32_t emit(int n, Child&& child) {
        const std::uint32_t self = std::uint32_t(out_.nodes.size());
        out_.nodes.emplace_back();
        empty_slots(out_.nodes[self]);
        for (int k = 0; k < n; ++k) {
            const Slot slot = child(k);
            BvhNode& nd = out_.nodes[self];
            for (int a = 0; a < 3; ++a) nd.box[a][k] = slot.box.lo[a], nd.box[a + 3][k] = slot.box.hi[a];
            nd.first[k] = slot.first, nd.count[k] = std::uint8_t(slot.count);
            if (slot.count > 0) out_.leaves += 1;
        }
        return self;
    }

    // The loop both strategies share: while the node has fewer than 8 children, split the
    // splittable child that `before` ranks first (the earliest among equals) with `split(pick,
    // count)`, which puts the two halves at `pick` and `count`, or returns false to stop.
    // Returns the number of children.
    template <class Kid, class Split, class Splittable, class Before>
    static int split_until_full(Kid (&kids)[kBvhWidth], Split&& split, Splittable&& splittable, Before&& before) {
        int n = 1;
        while (n < kBvhWidth) {
            int pick = -1;
            for (int k = 0; k < n; ++k)
                if (splittable(kids[k]) && (pick < 0 || before(kids[k], kids[pick]))) pick = k;
            if (pick < 0 || !split(pick, n)) break;
            ++n;
        }
        return n;
    }

    static void empty_slots(BvhNode& nd) noexcept {
        for (int k = 0; k < kBvhWidth; ++k) {
            for (int a = 0; a < 3; ++a) nd.box[a][k] = INFINITY, nd.box[a + 3][k] = -INFINITY;
            nd.first[k] = 0, nd.count[k] = 0;
        }
    }

    // How much splitting a cluster is worth, compared as (rank, surface area): clusters too
    // big for a leaf (rank 2) come first; one that fits a leaf is split (rank 1) only while
    // that leaf would be more than half full; rank 0 is not split.
    std::pair<int, double> worth(const Cluster& c) const noexcept {
        const int rank = c.size() > leaf_max_ ? 2 : c.size() > leaf_max_ / 2 ? 1 : 0;
        return {rank, c.box.area()};
    }

    std::uint32_t leaf_max_;
    Bvh& out_;
    std::vector<Prim>& prims_;
    std::vector<std::uint32_t> codes_;  ///< Morton codes of prims_ in order (large builds only)
};

}  // namespace

void build_bvh(std::vector<BvhPrim>& prims, int leaf_max, Bvh& out) {
    Builder(prims, leaf_max, out).run();
}

}  // namespace lanecast::detail
