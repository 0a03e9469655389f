// Streams through the BVH (kernel/src/query/stream_kernels.hpp's bvh_stream: sorted into
// coherent packets where that pays, else eight consecutive rays at a time, together where
// coherent): the same id and t bits as brute force, each answer in its input slot —
// fans of rays from a few origins in order, one eye's fan shuffled (sorted back into packets),
// scattered rays (not sorted), duplicated rays, stream lengths that are not a multiple of the
// packet, a stream longer than one sorted segment, intervals, occlusion; every precision,
// formulation and ISA. Seeded; a failure prints the seed and the ray.
#include "bvh_scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

namespace lctest {
namespace {

template <class T>
class BvhStreamOrder : public ::testing::Test {};
TYPED_TEST_SUITE(BvhStreamOrder, RealTypes, RealTypeNames);

// `count` rays from `eye` through a small screen around the direction to a random sphere: the
// pixels of a 64-wide view in row order (coherent runs of eight), some duplicated.
template <class T>
std::vector<lanecast::Ray<T>> fan(Rng& rng, const std::vector<ObjectDesc>& objects, lanecast::Vec3 eye, int count) {
    const ObjectDesc* target = &objects[std::size_t(rng.below(int(objects.size())))];
    while (!target->is_sphere) target = &objects[std::size_t(rng.below(int(objects.size())))];
    const lanecast::Vec3 c = target->sphere.center;
    const double ax = c.x - eye.x, ay = c.y - eye.y, az = c.z - eye.z;
    const double len = std::sqrt(ax * ax + ay * ay + az * az) + 1e-300;
    std::vector<lanecast::Ray<T>> out;
    for (int k = 0; int(out.size()) < count; ++k) {
        const double u = 0.002 * (k % 64 - 32), v = 0.002 * (k / 64 - 8);
        const lanecast::Ray<T> r{T(eye.x), T(eye.y), T(eye.z), T(ax / len + u), T(ay / len + v), T(az / len)};
        out.push_back(r);
        if (rng.below(16) == 0 && int(out.size()) < count) out.push_back(r);  // a duplicate
    }
    return out;
}

// Every stream entry on rays[0, n) of both scenes: nearest hits, with intervals, occlusion.
template <class T>
void compare_streams(const ScenePair& s, const std::vector<lanecast::Ray<T>>& rays, std::size_t n, Rng& rng,
                     const std::string& what) {
    const std::span<const lanecast::Ray<T>> in(rays.data(), n);
    std::vector<lanecast::Hit<T>> hb(n), hv(n), ib(n), iv(n);
    ASSERT_EQ(s.brute.intersect(in, std::span(hb)), lanecast::Status::ok);
    ASSERT_EQ(s.bvh.intersect(in, std::span(hv)), lanecast::Status::ok);
    std::vector<lanecast::Interval<T>> range(n);
    for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(hb[i].id, hv[i].id) << what << " ray " << i << " of " << n << ": brute t " << hb[i].t << ", bvh t " << hv[i].t;
        ASSERT_EQ(std::memcmp(&hb[i].t, &hv[i].t, sizeof(T)), 0) << what << " ray " << i << " of " << n;
        range[i] = bvh_interval<T>(rng, hb[i].id >= 0 ? hb[i].t : T(1), T(s.brute.epsilon()));
    }
    std::vector<std::uint8_t> ob(n), ov(n);
    const std::span<const lanecast::Interval<T>> ranges(range);
    ASSERT_EQ(s.brute.intersect(in, ranges, std::span(ib)), lanecast::Status::ok);
    ASSERT_EQ(s.bvh.intersect(in, ranges, std::span(iv)), lanecast::Status::ok);
    ASSERT_EQ(s.brute.occluded(in, ranges, std::span(ob)), lanecast::Status::ok);
    ASSERT_EQ(s.bvh.occluded(in, ranges, std::span(ov)), lanecast::Status::ok);
    for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(ib[i].id, iv[i].id) << what << " interval ray " << i << " [" << range[i].tmin << ", " << range[i].tmax << "]";
        ASSERT_EQ(std::memcmp(&ib[i].t, &iv[i].t, sizeof(T)), 0) << what << " interval ray " << i;
        ASSERT_EQ(ob[i], ov[i]) << what << " occluded ray " << i;
    }
}

TYPED_TEST(BvhStreamOrder, CoherentAndShuffledStreamsEqualBruteForceInTheirSlots) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        const std::uint64_t seed = test_seed() ^ 0x57EA4ull;
        Rng rng(seed);
        const auto objects = bvh_objects(rng, 3000, 1);
        const ScenePair s = build_pair(objects, c);
        const std::string at = "seed " + std::to_string(seed);
        // Three eyes' fans one after another, in row order.
        std::vector<lanecast::Ray<T>> ordered;
        for (int e = 0; e < 3; ++e) {
            const auto f = fan<T>(rng, objects, rng.in_cube(40), 1000 + 37 * e);
            ordered.insert(ordered.end(), f.begin(), f.end());
        }
        for (const std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(9), ordered.size()})
            compare_streams<T>(s, ordered, n, rng, at + " in order");
        // One eye's fan shuffled: incoherent eights, ray by ray.
        auto shuffled = fan<T>(rng, objects, rng.in_cube(40), 3001);
        std::mt19937_64 g(seed);
        std::shuffle(shuffled.begin(), shuffled.end(), g);
        for (const std::size_t n : {std::size_t(13), std::size_t(1024), shuffled.size()})
            compare_streams<T>(s, shuffled, n, rng, at + " shuffled");
    });
}

// Scattered rays (origins all over the scene, directions in every octant): sorting them does
// not pay, so the stream goes eight consecutive rays at a time, ray by ray.
TYPED_TEST(BvhStreamOrder, ScatteredStreamsEqualBruteForceInTheirSlots) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        const std::uint64_t seed = test_seed() ^ 0x5CA77ull;
        Rng rng(seed);
        const auto objects = bvh_objects(rng, 3000, 1);
        const ScenePair s = build_pair(objects, c);
        std::vector<lanecast::Ray<T>> rays(2500);
        for (auto& r : rays) r = to_real<T>(bvh_ray(rng, objects));
        compare_streams<T>(s, rays, rays.size(), rng, "seed " + std::to_string(seed) + " scattered");
    });
}

// A shuffled fan longer than one sorted segment (kOrderSegment = 2^20 rays): the second
// segment's answers must reach their own slots too. One config (the best ISA, stable), float.
TEST(BvhStreamSegments, AShuffledStreamLongerThanOneSortedSegment) {
    const std::uint64_t seed = test_seed() ^ 0x5E6ull;
    Rng rng(seed);
    const auto objects = bvh_objects(rng, 800, 1);
    const ScenePair s = build_pair(objects, Config{lanecast::Isa::best, lanecast::Quadratic::stable});
    auto rays = fan<float>(rng, objects, rng.in_cube(40), (1 << 20) + 4099);
    std::mt19937_64 g(seed);
    std::shuffle(rays.begin(), rays.end(), g);
    compare_streams<float>(s, rays, rays.size(), rng, "seed " + std::to_string(seed) + " two segments");
}

}  // namespace
}  // namespace lctest
