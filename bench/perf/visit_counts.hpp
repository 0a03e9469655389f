#pragma once
// BVH visits per ray on the scale rows' workloads (docs/design.md §12): nodes and leaves, counted
// by the library's own walks instantiated with their counting flag (kernel/src/bvh/bvh_counts.hpp)
// in this benchmark alone, so the library's kernels never pay for it.
#include <lanecast/lanecast.hpp>

#include <span>
#include <vector>

namespace lanecast::bench {

/// Visits per ray. `node_tests` and `leaf_solves` count a packet's visit once (its rays share
/// the test or the solve); `nodes` and `leaves` count it once per ray entering it.
struct RayVisits {
    double nodes = 0, leaves = 0, node_tests = 0, leaf_solves = 0;
};

/// Whether the counting walks can run here (they are compiled for AVX2).
[[nodiscard]] bool visit_counts_available();

/// The float BVH of `scene` (a scene of spheres only, stable formulation) walked as
/// Scene::intersect walks it: packets, a stream (sorted when that pays), an occlusion stream
/// with intervals.
[[nodiscard]] RayVisits count_packet_visits(const Scene& scene, const std::vector<RayPacket<float>>& packets);
[[nodiscard]] RayVisits count_stream_visits(const Scene& scene, std::span<const Ray<float>> rays);
[[nodiscard]] RayVisits count_occluded_visits(const Scene& scene, std::span<const Ray<float>> rays,
                                              std::span<const Interval<float>> intervals);

}  // namespace lanecast::bench
