// The BVH walks' visit counting (kernel/src/bvh/bvh_counts.hpp, Walk::count), which the
// benchmarks' nodes_per_ray and leaves_per_ray report: the library's own walks for AVX2,
// instantiated here with the counting flag as bench/perf/visit_counts.cpp does. Exact counts
// where they are known: a ray that misses the root box tests the root and nothing else; eight
// copies of one ray in a packet enter what that ray enters, eight times over, in one walk.
// And, with the same walks at hand, the streams' choice to sort (sorting_pays).
#include "query/stream_kernels.hpp"
#include "scene/scene_impl.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace {

using lanecast::detail::visit_counts;
using lanecast::detail::VisitCounts;
constexpr unsigned kSpheres = lanecast::detail::kSpheres;

lanecast::Scene cloud() {
    std::mt19937_64 g(0xC0017);
    std::uniform_real_distribution<double> u(-1, 1);
    lanecast::SceneBuilder b;
    b.accel(lanecast::Accel::bvh);
    for (int i = 0; i < 4000; ++i) b.add(lanecast::SphereDesc{{u(g), u(g), u(g)}, 0.02, {1, 1, 1}});
    return *b.build(lanecast::Precisions::float_only);
}

// One ray's walk, the single-ray traversal (bvh_traverse.hpp).
VisitCounts one_ray(const lanecast::Scene& s, const lanecast::Ray<float>& r) {
    visit_counts = {};
    const float o[3] = {r.ox, r.oy, r.oz}, d[3] = {r.dx, r.dy, r.dz};
    float t = 0;
    std::int32_t id = 0;
    lanecast::detail::bvh_query<float, xsimd::avx2, kSpheres, lanecast::detail::Walk{.count = true}>(
        s.impl().soa<float>().view, o, d, float(s.epsilon()), INFINITY, t, id);
    return visit_counts;
}

TEST(VisitCounts, ARayMissingTheRootBoxTestsOnlyTheRoot) {
    if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "the counting walks are compiled for AVX2";
    const lanecast::Scene s = cloud();
    const VisitCounts c = one_ray(s, {5, 5, 5, 1, 0, 0});  // away from the cloud
    EXPECT_EQ(c.nodes, 1u);
    EXPECT_EQ(c.ray_nodes, 1u);
    EXPECT_EQ(c.leaves, 0u);
}

TEST(VisitCounts, EightCopiesOfARayEnterWhatItEntersEightTimesInOneWalk) {
    if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "the counting walks are compiled for AVX2";
    const lanecast::Scene s = cloud();
    const lanecast::Ray<float> r{0.05f, 0.1f, 4.0f, 0.01f, -0.02f, -1.0f};  // through the cloud
    const VisitCounts single = one_ray(s, r);
    EXPECT_GE(single.nodes, 2u);
    EXPECT_GE(single.leaves, 1u);
    EXPECT_EQ(single.ray_nodes, single.nodes);
    lanecast::RayPacket<float> p{};
    for (int l = 0; l < 8; ++l) p.ox[l] = r.ox, p.oy[l] = r.oy, p.oz[l] = r.oz, p.dx[l] = r.dx, p.dy[l] = r.dy, p.dz[l] = r.dz;
    const auto& v = s.impl().soa<float>().view;
    ASSERT_TRUE((lanecast::detail::as_vectors<float, xsimd::avx2>(v, p, 0xFF)));
    visit_counts = {};
    lanecast::HitPacket<float> h;
    lanecast::detail::packet_query<float, xsimd::avx2, kSpheres, lanecast::RayPacket<float>, true>(v, p, nullptr, h, 0xFF, true);
    EXPECT_EQ(visit_counts.nodes, single.nodes);
    EXPECT_EQ(visit_counts.leaves, single.leaves);
    EXPECT_EQ(visit_counts.ray_nodes, 8 * single.nodes);
    EXPECT_EQ(visit_counts.ray_leaves, 8 * single.leaves);
}

// Whether a stream is sorted into packets (stream_kernels.hpp, sorting_pays): one eye's rays in
// random order are, rays from scattered origins in every direction are not.
TEST(StreamSort, AShuffledViewIsSortedScatteredRaysAreNot) {
    if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "the walks here are compiled for AVX2";
    const lanecast::Scene s = cloud();
    std::mt19937_64 g(0x50A7);
    std::uniform_real_distribution<float> u(-1, 1);
    std::vector<lanecast::Ray<float>> view, scattered;
    for (int k = 0; k < 4096; ++k) {
        view.push_back({0, 0, 4, 0.25f * u(g), 0.25f * u(g), -1});  // uniform over the window: a view in random order
        scattered.push_back({u(g), u(g), u(g), u(g), u(g), u(g)});
    }
    const auto& v = s.impl().soa<float>().view;
    const auto stream = [](const std::vector<lanecast::Ray<float>>& r) {
        return lanecast::RayStream<float>{&r.data()->ox, &r.data()->dx, r.size(), 6};
    };
    EXPECT_TRUE((lanecast::detail::sorting_pays<float, xsimd::avx2>(v, stream(view))));
    EXPECT_FALSE((lanecast::detail::sorting_pays<float, xsimd::avx2>(v, stream(scattered))));
}

}  // namespace
