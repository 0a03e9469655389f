// The counting walks (visit_counts.hpp): the library's packet and stream kernels for AVX2,
// instantiated here with Walk::count. Compiled with the AVX2 kernel file's flags
// (bench/perf/CMakeLists.txt). AVX-512 walks the same: 8 rays a packet, box tests that keep the
// same children (bvh_packet_node.hpp), solves that give the same t. (SSE4.2 walks a packet as
// two vectors of 4 rays, so its counts differ.)
#include "visit_counts.hpp"

#include "query/stream_kernels.hpp"
#include "scene/scene_impl.hpp"

#include <cstdint>
#include <stdexcept>

namespace lanecast::bench {

namespace {

using detail::visit_counts;
constexpr unsigned kSpheresOnly = detail::kSpheres;

const detail::SceneView<float>& float_view(const Scene& scene) {
    const Scene::Impl& m = scene.impl();
    if (!m.has_float || m.accel != Accel::bvh || m.variant != kSpheresOnly)
        throw std::invalid_argument("visit counts need a float BVH scene of spheres only, stable formulation");
    return m.soa<float>().view;
}

RayVisits per_ray(std::size_t rays) {
    const double n = double(rays);
    const detail::VisitCounts& c = visit_counts;
    return {double(c.ray_nodes) / n, double(c.ray_leaves) / n, double(c.nodes) / n, double(c.leaves) / n};
}

}  // namespace

bool visit_counts_available() { return __builtin_cpu_supports("avx2") != 0; }

RayVisits count_packet_visits(const Scene& scene, const std::vector<RayPacket<float>>& packets) {
    const auto& v = float_view(scene);
    visit_counts = {};
    for (const RayPacket<float>& p : packets) {
        HitPacket<float> h;
        detail::packet_query<float, xsimd::avx2, kSpheresOnly, RayPacket<float>, true>(
            v, p, nullptr, h, 0xFF, detail::as_vectors<float, xsimd::avx2>(v, p, 0xFF));
    }
    return per_ray(packets.size() * 8);
}

RayVisits count_stream_visits(const Scene& scene, std::span<const Ray<float>> rays) {
    const auto& v = float_view(scene);
    visit_counts = {};
    const RayStream<float> rs{&rays.data()->ox, &rays.data()->dx, rays.size(), sizeof(Ray<float>) / sizeof(float)};
    detail::bvh_stream<float, xsimd::avx2, kSpheresOnly, detail::Walk{.count = true}>(
        v, rs, [](std::size_t, bool, float, std::int32_t) {});
    return per_ray(rays.size());
}

RayVisits count_occluded_visits(const Scene& scene, std::span<const Ray<float>> rays,
                                std::span<const Interval<float>> intervals) {
    const auto& v = float_view(scene);
    visit_counts = {};
    RayStream<float> rs{&rays.data()->ox, &rays.data()->dx, rays.size(), sizeof(Ray<float>) / sizeof(float)};
    rs.tmin = &intervals.data()->tmin, rs.tmax = &intervals.data()->tmax;
    rs.interval_stride = sizeof(Interval<float>) / sizeof(float);
    detail::bvh_stream<float, xsimd::avx2, kSpheresOnly, detail::Walk{.any_hit = true, .count = true}>(
        v, rs, [](std::size_t, bool, float, std::int32_t) {});
    return per_ray(rays.size());
}

}  // namespace lanecast::bench
