#pragma once
// The BVH of a scene being built: boxes from the sphere descriptions, the tree, the leaf order.
#include "scene_impl.hpp"

#include <cstdint>
#include <vector>

namespace lanecast::detail {

/// Scenes with at least this many spheres get a BVH under Accel::automatic: below it the
/// brute-force loop is faster (measured: crossover/<n>/... in lanecast_bench, README
/// "Performance": packets of pinhole rays break even at 512 spheres, incoherent streams near 1000).
inline constexpr std::size_t kBvhCrossover = 768;

/// Builds `out` over the spheres `sphere_ids` (object ids, id order) with leaves of at most
/// `leaf_max` spheres, and returns the same ids in leaf order (the order the SoA arrays take).
/// Boxes bound the float and the double sphere alike, rounded outward to float.
std::vector<std::uint32_t> build_scene_bvh(const Scene::Impl& scene,
                                           const std::vector<std::uint32_t>& sphere_ids, int leaf_max, Bvh& out);

}  // namespace lanecast::detail
