// intersect/<workload>/<rays>/<engine>/<precision>, nan_lanes/..., sweep/intersect/<n>/<engine>/<precision>.
#include "benchmarks.hpp"
#include "embree_engine.hpp"
#include "intersect_engines.hpp"

namespace lanecast::bench {

namespace {

void register_engines(const std::string& prefix, const std::string& workload_name, RayKind kind) {
    register_kernel_intersect<float>(prefix + "/kernel/float", workload_name, kind);
    register_kernel_intersect<double>(prefix + "/kernel/double", workload_name, kind);
    register_scalar_ref_intersect(prefix + "/scalar_ref/double", workload_name, kind);
    if (embree_available()) register_embree_intersect(prefix + "/embree/float", workload_name, kind);
}

}  // namespace

void register_intersect_benchmarks() {
    const char* workloads[] = {"spheres:1", "spheres:8", "spheres:35", "spheres:256", "spheres:1000",
                               "planes:1",  "planes:8",  "mixed"};
    for (const std::string w : workloads)
        for (const RayKind kind : {RayKind::general, RayKind::coherent})
            register_engines("intersect/" + w + "/" + to_string(kind), w, kind);
    for (const RayKind kind : {RayKind::general, RayKind::coherent})
        for (const int nan_lanes : {0, 1, 4, 8})
            register_nan_lanes(std::string("nan_lanes/spheres:256/") + to_string(kind) + "/kernel/float/nan:" +
                                   std::to_string(nan_lanes),
                               "spheres:256", kind, nan_lanes);
}

void register_intersect_sweep() {
    for (const std::size_t n : kSweepCounts) {
        const std::string prefix = "sweep/intersect/" + std::to_string(n);
        const std::string w = "spheres:" + std::to_string(n);
        register_kernel_intersect<float>(prefix + "/kernel/float", w, RayKind::general);
        if (embree_available()) register_embree_intersect(prefix + "/embree/float", w, RayKind::general);
        // 4096 rays × n tests: 0.6 s per pass at n = 100000, so the reference stops at 10000.
        if (n <= 10000) register_scalar_ref_intersect(prefix + "/scalar_ref/double", w, RayKind::general);
    }
}

}  // namespace lanecast::bench
