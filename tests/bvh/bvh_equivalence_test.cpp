// BVH against brute force, bit for bit (docs/design.md §12): the same id and the same t bits on
// every entry point — RayPacket (with masks and intervals), CoherentPacket (general and
// orthographic directions), the stream spans and RayStream, and occlusion — for every
// precision, formulation and ISA. Seeded; a failure prints the seed, the ray and the lane.
#include "bvh_scenes.hpp"
#include "packets.hpp"
#include "sanitized.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>
#include <string>

namespace lctest {
namespace {

template <class T>
std::string bits(T v) {
    using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g (0x%llx)", double(v), static_cast<unsigned long long>(std::bit_cast<U>(v)));
    return buf;
}

template <class T>
void expect_same(const T* t_a, const std::int32_t* id_a, const T* t_b, const std::int32_t* id_b, int n,
                 const std::string& where) {
    for (int l = 0; l < n; ++l) {
        ASSERT_EQ(id_a[l], id_b[l]) << where << " lane " << l << ": brute t " << bits(t_a[l]) << ", bvh t " << bits(t_b[l]);
        ASSERT_EQ(std::memcmp(&t_a[l], &t_b[l], sizeof(T)), 0)
            << where << " lane " << l << ": brute t " << bits(t_a[l]) << ", bvh t " << bits(t_b[l]);
    }
}

template <class T>
class BvhEquivalence : public ::testing::Test {};
TYPED_TEST_SUITE(BvhEquivalence, RealTypes, RealTypeNames);

// Runs every entry point on `rays` against both scenes and compares.
template <class T>
void compare_all(const ScenePair& s, const std::vector<lanecast::Ray<T>>& rays, Rng& rng, const std::string& what) {
    const T eps = T(s.brute.epsilon());
    const std::size_t n = rays.size() / 8 * 8;
    std::vector<lanecast::Hit<T>> hb(n), hv(n);
    ASSERT_EQ(s.brute.intersect(std::span<const lanecast::Ray<T>>(rays.data(), n), std::span(hb)), lanecast::Status::ok);
    ASSERT_EQ(s.bvh.intersect(std::span<const lanecast::Ray<T>>(rays.data(), n), std::span(hv)), lanecast::Status::ok);
    std::vector<lanecast::Interval<T>> iv(n);
    for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(hb[i].id, hv[i].id) << what << " stream ray " << i << ": brute t " << bits(hb[i].t) << " bvh t " << bits(hv[i].t);
        ASSERT_EQ(std::memcmp(&hb[i].t, &hv[i].t, sizeof(T)), 0) << what << " stream ray " << i << ": " << bits(hb[i].t) << " vs " << bits(hv[i].t);
        iv[i] = bvh_interval<T>(rng, hb[i].id >= 0 ? hb[i].t : T(1), eps);
    }
    // Stream with intervals, and the occlusion of the same rays: equal, and == (nearest t < tmax).
    std::vector<lanecast::Hit<T>> ib(n), ivh(n);
    std::vector<std::uint8_t> ob(n), ov(n);
    ASSERT_EQ(s.brute.intersect(std::span<const lanecast::Ray<T>>(rays.data(), n), std::span<const lanecast::Interval<T>>(iv), std::span(ib)), lanecast::Status::ok);
    ASSERT_EQ(s.bvh.intersect(std::span<const lanecast::Ray<T>>(rays.data(), n), std::span<const lanecast::Interval<T>>(iv), std::span(ivh)), lanecast::Status::ok);
    ASSERT_EQ(s.brute.occluded(std::span<const lanecast::Ray<T>>(rays.data(), n), std::span<const lanecast::Interval<T>>(iv), std::span(ob)), lanecast::Status::ok);
    ASSERT_EQ(s.bvh.occluded(std::span<const lanecast::Ray<T>>(rays.data(), n), std::span<const lanecast::Interval<T>>(iv), std::span(ov)), lanecast::Status::ok);
    for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(ib[i].id, ivh[i].id) << what << " interval ray " << i << " [" << bits(iv[i].tmin) << ", " << bits(iv[i].tmax) << "]";
        ASSERT_EQ(std::memcmp(&ib[i].t, &ivh[i].t, sizeof(T)), 0) << what << " interval ray " << i;
        ASSERT_EQ(ob[i], ov[i]) << what << " occluded ray " << i;
        ASSERT_EQ(ob[i] != 0, ib[i].t < iv[i].tmax) << what << " occluded != (nearest t < tmax), ray " << i;
    }
    // Packets: all lanes and partial masks, with and without intervals; coherent packets share
    // the first ray's direction, or the orthographic one.
    for (std::size_t p = 0; p < n; p += 8) {
        const auto rp = pack(&rays[p]);
        const lanecast::LaneMask mask = (p / 8) % 3 == 0 ? lanecast::kAllLanes : lanecast::LaneMask(rng.below(256));
        lanecast::IntervalPacket<T> ip{};
        for (int l = 0; l < 8; ++l) ip.tmin[l] = iv[p + std::size_t(l)].tmin, ip.tmax[l] = iv[p + std::size_t(l)].tmax;
        const std::string at = what + " packet " + std::to_string(p / 8) + " mask " + std::to_string(mask);
        lanecast::HitPacket<T> a, b;
        ASSERT_EQ(s.brute.intersect(rp, a, mask), lanecast::Status::ok);
        ASSERT_EQ(s.bvh.intersect(rp, b, mask), lanecast::Status::ok);
        expect_same(a.t, a.id, b.t, b.id, 8, at);
        ASSERT_EQ(s.brute.intersect(rp, ip, a, mask), lanecast::Status::ok);
        ASSERT_EQ(s.bvh.intersect(rp, ip, b, mask), lanecast::Status::ok);
        expect_same(a.t, a.id, b.t, b.id, 8, at + " intervals");
        lanecast::LaneMask oa = 0, obm = 0;
        ASSERT_EQ(s.brute.occluded(rp, ip, oa, mask), lanecast::Status::ok);
        ASSERT_EQ(s.bvh.occluded(rp, ip, obm, mask), lanecast::Status::ok);
        ASSERT_EQ(oa, obm) << at << " occluded";
        for (int l = 0; l < 8; ++l) ASSERT_EQ(((oa >> l) & 1) != 0, a.t[l] < ip.tmax[l]) << at << " lane " << l;
        // A pinhole-like packet: the first ray's origin, directions fanned slightly around its
        // direction, so the rays share an octant and walk the tree as one hull.
        lanecast::RayPacket<T> fan = rp;
        for (int l = 0; l < 8; ++l) {
            fan.ox[l] = rp.ox[0], fan.oy[l] = rp.oy[0], fan.oz[l] = rp.oz[0];
            fan.dx[l] = rp.dx[0] * T(1 + 0.01 * (l % 4)), fan.dy[l] = rp.dy[0] * T(1 - 0.01 * (l / 4)), fan.dz[l] = rp.dz[0];
        }
        ASSERT_EQ(s.brute.intersect(fan, ip, a, mask), lanecast::Status::ok);
        ASSERT_EQ(s.bvh.intersect(fan, ip, b, mask), lanecast::Status::ok);
        expect_same(a.t, a.id, b.t, b.id, 8, at + " fan");
        ASSERT_EQ(s.brute.occluded(fan, ip, oa, mask), lanecast::Status::ok);
        ASSERT_EQ(s.bvh.occluded(fan, ip, obm, mask), lanecast::Status::ok);
        ASSERT_EQ(oa, obm) << at << " fan occluded";
        for (const bool ortho : {false, true}) {
            const auto cp = ortho ? pack_coherent(&rays[p], T(0), T(0), T(-1)) : pack_coherent(&rays[p], rays[p].dx, rays[p].dy, rays[p].dz);
            ASSERT_EQ(s.brute.intersect(cp, a, mask), lanecast::Status::ok);
            ASSERT_EQ(s.bvh.intersect(cp, b, mask), lanecast::Status::ok);
            expect_same(a.t, a.id, b.t, b.id, 8, at + (ortho ? " coherent ortho" : " coherent"));
        }
    }
    // RayStream read in place from rows ox,oy,oz,dx,dy,dz (stride 6), outputs strided.
    std::vector<T> rows(6 * n), tb(n), tv(n);
    std::vector<std::int32_t> idb(n), idv(n);
    std::memcpy(rows.data(), rays.data(), rows.size() * sizeof(T));
    const lanecast::RayStream<T> rs{rows.data(), rows.data() + 3, n, 6};
    ASSERT_EQ(s.brute.intersect(rs, lanecast::HitStream<T>{tb.data(), idb.data()}), lanecast::Status::ok);
    ASSERT_EQ(s.bvh.intersect(rs, lanecast::HitStream<T>{tv.data(), idv.data()}), lanecast::Status::ok);
    expect_same(tb.data(), idb.data(), tv.data(), idv.data(), int(n), what + " RayStream");
}

template <class T>
void run_case(int spheres, int planes, int rays_per_scene, std::uint64_t salt) {
    for_each_config([&](const Config& c) {
        const std::uint64_t seed = test_seed() ^ salt;
        Rng rng(seed);
        const auto objects = bvh_objects(rng, spheres, planes);
        const ScenePair s = build_pair(objects, c);
        ASSERT_EQ(s.brute.accel(), lanecast::Accel::none);
        ASSERT_EQ(s.bvh.accel(), lanecast::Accel::bvh) << s.bvh.describe();
        std::vector<lanecast::Ray<T>> rays;
        for (int i = 0; i < rays_per_scene; ++i) rays.push_back(to_real<T>(bvh_ray(rng, objects)));
        compare_all<T>(s, rays, rng, "seed " + std::to_string(seed) + " spheres " + std::to_string(spheres) +
                                         " planes " + std::to_string(planes));
    });
}

TYPED_TEST(BvhEquivalence, SmallScenes) {
    for (int n : {1, 2, 7, 9, 17, 33}) run_case<TypeParam>(n, n % 3, 256, 0x51ull * std::uint64_t(n));
}
TYPED_TEST(BvhEquivalence, StressSceneWithPlanes) { run_case<TypeParam>(2000, 4, sanitized_count(2048), 0xB7Full); }
TYPED_TEST(BvhEquivalence, StressSceneSpheresOnly) { run_case<TypeParam>(5000, 0, sanitized_count(2048), 0xC0FFEEull); }

// Exactly duplicated spheres everywhere: every hit is an exact tie, the lowest id must win.
TYPED_TEST(BvhEquivalence, DuplicatesTieToLowerId) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        Rng rng(test_seed() ^ 0xD0Bull);
        std::vector<ObjectDesc> objects;
        for (int i = 0; i < 300; ++i) objects.push_back(sphere(rng.in_cube(5), 1.0));
        for (int i = 0; i < 300; ++i) objects.push_back(objects[std::size_t(i)]);
        const ScenePair s = build_pair(objects, c);
        std::vector<lanecast::Ray<T>> rays;
        for (int i = 0; i < 2048; ++i) rays.push_back(to_real<T>(bvh_ray(rng, objects)));
        compare_all<T>(s, rays, rng, "duplicates");
        std::vector<lanecast::Hit<T>> h(rays.size());
        ASSERT_EQ(s.bvh.intersect(std::span<const lanecast::Ray<T>>(rays), std::span(h)), lanecast::Status::ok);
        for (const auto& x : h) ASSERT_LT(x.id, 300);  // never the later copy
    });
}

// Just below and just above the crossover (768 spheres, kernel/src/bvh/bvh_scene.hpp): the automatic
// choice flips, the answers do not.
TYPED_TEST(BvhEquivalence, AroundTheCrossover) {
    using T = TypeParam;
    for (const int n : {700, 767, 768, 769, 900}) {
        Rng rng(test_seed() ^ std::uint64_t(n));
        const auto objects = bvh_objects(rng, n, 1);
        const Config c{lanecast::supported_isas().back(), lanecast::Quadratic::stable};
        auto automatic = builder_for(objects, c).build();
        auto brute = builder_for(objects, c).accel(lanecast::Accel::none).build();
        ASSERT_TRUE(automatic && brute);
        const std::size_t spheres = automatic->sphere_count();
        EXPECT_EQ(automatic->accel(), spheres >= 768 ? lanecast::Accel::bvh : lanecast::Accel::none) << automatic->describe();
        std::vector<lanecast::Ray<T>> rays;
        for (int i = 0; i < 1024; ++i) rays.push_back(to_real<T>(bvh_ray(rng, objects)));
        compare_all<T>(ScenePair{*brute, *automatic}, rays, rng, "crossover n " + std::to_string(n));
    }
}

}  // namespace
}  // namespace lctest
