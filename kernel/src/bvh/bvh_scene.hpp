#pragma once
// The BVH of a scene being built: boxes from the sphere descriptions, the tree, the leaf order.
#include "bvh/bvh.hpp"

#include <lanecast/scene.hpp>

#include <cstdint>
#include <vector>

namespace lanecast::detail {

/// Scenes with at least this many spheres get a BVH under Accel::automatic: below it the
/// brute-force loop is faster (measured: crossover/<n>/... in lanecast_bench, README
/// "General rays at scale": packets of pinhole rays break even near 128 spheres, incoherent
/// streams at 512–1000).
inline constexpr std::size_t kBvhCrossover = 768;

/// Builds `out` over `spheres` (the builder's descriptions, id order) with leaves of at most
/// `leaf_max` spheres, and returns the leaf order: position k of the SoA arrays holds sphere
/// spheres[order[k]]. Boxes bound the float and the double sphere alike, rounded outward to float.
std::vector<std::uint32_t> build_scene_bvh(const std::vector<SphereDesc>& spheres, int leaf_max, Bvh& out);

}  // namespace lanecast::detail
