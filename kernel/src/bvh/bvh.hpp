#pragma once
// The wide BVH over a scene's spheres (docs/design.md §12): nodes of 8 children whose boxes
// are stored as SoA floats, so one vector instruction per slab tests all 8 children against
// one ray. Leaves are contiguous runs of the scene's sphere SoA arrays, which the build
// reorders into leaf order; planes (unbounded) stay outside. Both precisions share the float
// boxes: each box is rounded outward from the float and the double sphere alike, and every
// query widens it further by a per-ray pad that covers the rounding of the sphere solves
// (bvh_traverse.hpp), so no ray the brute-force loop would hit is ever culled.
#include "common/aligned_vector.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lanecast::detail {

inline constexpr int kBvhWidth = 8;
/// The deepest tree build_bvh makes: SAH splits to level 32 (bvh_build.cpp's kSahDepth, Morton
/// levels included), then median splits, each level at least halving a cluster of more than one
/// sphere, so at most 31 more below 2^32 spheres (ids are 32-bit). The traversal stacks are
/// sized by it (bvh_stack.hpp).
inline constexpr int kBvhMaxDepth = 64;

/// Eight children. Slab planes `box[a][c]`: a = 0..2 lower x, y, z; a = 3..5 upper x, y, z.
/// An empty slot has lower = +inf and upper = −inf (no ray can enter it, no NaN arises).
/// `count[c]` = 0: child c is node `first[c]`; > 0: a leaf of spheres [first, first + count).
struct alignas(64) BvhNode {
    float box[6][kBvhWidth];
    std::uint32_t first[kBvhWidth];
    std::uint8_t count[kBvhWidth];
};

/// The tree plus what a query needs to bound the rounding of the sphere solves.
struct Bvh {
    AlignedVector<BvhNode> nodes;  ///< nodes[0] is the root
    std::size_t leaves = 0;
    int depth = 0;                 ///< node levels, root = 1
    double extent = 0;             ///< max over spheres of |cx| + |cy| + |cz| + r (>= |c| + r)
    double min_radius = 0;         ///< smallest radius (the textbook pad divides by it)
    /// The same two in float for float rays' pads (bvh_traverse.hpp, float_box_pad), rounded up:
    /// `extent`, and 64 u_float (1 + 2^−18) / min_radius.
    float extent_f = 0, textbook_f = 0;
};

/// One sphere as the builder moves it: its box (already rounded outward), the box's centre,
/// and the sphere's position in the caller's list.
struct BvhPrim {
    float lo[3], hi[3];
    float c[3];
    std::uint32_t index;
};

/// Builds the tree over `prims`: ranges of more than 512 spheres split by Morton code
/// (bvh_morton.hpp), smaller ones by binned SAH (Wald 2007), 8-wide by repeatedly splitting
/// the child with the largest surface area; leaves hold at most `leaf_max` (<= 255) spheres.
/// `prims` is reordered: afterwards leaf entry k is sphere prims[k].index.
/// Single-threaded.
void build_bvh(std::vector<BvhPrim>& prims, int leaf_max, Bvh& out);

// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {
/// Starts loading node `i`'s 4 cache lines (a walk that will visit it soon).
inline void prefetch_node(const Bvh& bvh, std::uint32_t i) noexcept {
    const char* node = reinterpret_cast<const char*>(bvh.nodes.data() + i);
    for (int line = 0; line < int(sizeof(BvhNode)); line += 64) __builtin_prefetch(node + line);
}
}  // namespace

}  // namespace lanecast::detail
