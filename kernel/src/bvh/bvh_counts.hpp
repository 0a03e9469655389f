#pragma once
// What a BVH walk visited, counted only by walks instantiated with Walk::count: the benchmarks'
// visit counters (bench/perf/visit_counts.cpp). The library's own kernels never count, so they
// pay nothing for it.
#include <cstdint>

namespace lanecast::detail {

/// Visits since the counting thread last reset them. A packet's visit counts once in `nodes` /
/// `leaves` and once per ray entering it in `ray_nodes` / `ray_leaves`; a single ray's, once in
/// each.
struct VisitCounts {
    std::uint64_t nodes = 0, leaves = 0, ray_nodes = 0, ray_leaves = 0;
};

/// The counting walks' tally (per thread, so that a counting run on several threads is safe).
inline thread_local VisitCounts visit_counts;

}  // namespace lanecast::detail
