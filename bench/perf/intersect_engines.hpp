#pragma once
/// \file intersect_engines.hpp
/// One packet-API benchmark per engine over a workload's 4096 rays of one kind. Counters:
/// rays/s, tests/s (rays × objects per second) and, for the brute-force engines (kernel,
/// scalar_ref), limit_fraction (tests/s ÷ the per-core bound of docs/design.md §9 for that ray kind
/// and precision). The bound assumes every test runs the full solve; a kernel that skips the
/// sqrt/div when no lane can hit can exceed 1 on sparse scenes such as these random ones.
#include "intersect_workloads.hpp"

#include <string>

namespace lanecast::bench {

/// Scene::intersect on RayPacket<T> (general) or CoherentPacket<T> (coherent), checked once.
template <class T>
void register_kernel_intersect(const std::string& name, const std::string& workload_name, RayKind kind);

/// World<double>::hit_bare_bones_objects per ray (the reference itself: not checked).
void register_scalar_ref_intersect(const std::string& name, const std::string& workload_name, RayKind kind);

/// rtcIntersect8 per packet (coherent rays with the coherent context flag), checked once.
void register_embree_intersect(const std::string& name, const std::string& workload_name, RayKind kind);

/// The kernel's float general or coherent packets with NaN origins in `nan_lanes` lanes
/// (1: lane 3; 4: lanes 0, 2, 4, 6; 8: all). Checked once: NaN lanes miss, the others equal
/// the all-valid packets' hits exactly.
void register_nan_lanes(const std::string& name, const std::string& workload_name, RayKind kind, int nan_lanes);

}  // namespace lanecast::bench
