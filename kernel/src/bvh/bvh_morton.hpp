#pragma once
// Morton order of the BVH builder's primitives (docs/design.md §12): the top levels of a large
// tree are split where the primitives' Morton codes change bit (Lauterbach et al. 2009, "Fast
// BVH Construction on GPUs"), which needs no pass over the primitives per split.
#include "bvh/bvh.hpp"

#include <cstdint>
#include <vector>

namespace lanecast::detail {

/// Sorts `prims` by the 30-bit Morton code of their centroids and returns the codes in that
/// order; ties keep their order. Axis a's cell is floor((c − lo) · (1024 / (hi − lo))), at most
/// 1023, over the centroids' bounds [lo, hi] in double (0 if hi = lo); bit i of the x, y, z
/// cells is bit 3i + 2, 3i + 1, 3i of the code.
/// Linear time (radix sort); the records are gathered into a second array (briefly 56 bytes
/// per primitive above the input: the copy and the 16-byte sort keys).
std::vector<std::uint32_t> morton_sort(std::vector<BvhPrim>& prims);

}  // namespace lanecast::detail
