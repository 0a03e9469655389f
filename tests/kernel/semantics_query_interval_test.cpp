// Per-ray intervals and occlusion (docs/design.md §14) against scalar_ref's bounded hit and
// shadow_hit in the kernel's precision and formulation, randomized and seeded (seed, scene, ray
// and lane printed on failure), on every ISA × formulation, packets (random active lanes) and
// streams: tmin or tmax placed exactly at the reference's nearest root (strictness), tmax = 0,
// tmin ≥ tmax, NaN bounds, huge and infinite tmax. On every ray, occluded == (nearest t < tmax).
#include "equivalence_bounds.hpp"
#include "oracle.hpp"
#include "random_scene.hpp"
#include "rng.hpp"
#include "test_config.hpp"
#include "ulp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

namespace lctest {
namespace {

template <class T>
class QueryInterval : public testing::Test {};
TYPED_TEST_SUITE(QueryInterval, RealTypes, RealTypeNames);

// Where kernel and reference disagree, the ray must be in an ambiguity band or its unbounded
// kernel answer must already differ from the reference's in t bits (then a bound placed at the
// reference's root may fall on either side of the kernel's root): at most kMaxExcused per scene.
constexpr long kMaxExcused = 40;

template <class T>
lanecast::Interval<T> random_interval(Rng& rng, T eps, T root) {
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    switch (rng.below(9)) {
        case 0: return {eps, inf};
        case 1: return {root, inf};           // strict at tmin: the root itself is excluded
        case 2: return {eps, root};           // strict at tmax
        case 3: return {0, 0};                // tmax = 0
        case 4: { const T a = T(rng.uniform(0, 30)); return {a, T(a * T(rng.unit()))}; }  // tmin >= tmax
        case 5: return rng.chance(0.5) ? lanecast::Interval<T>{nan, inf} : lanecast::Interval<T>{eps, nan};
        case 6: return {rng.chance(0.5) ? -inf : eps, rng.chance(0.5) ? std::numeric_limits<T>::max() : T(1e30)};
        case 7: return {std::nextafter(root, -inf), std::nextafter(root, inf)};  // only the root itself
        default: { const T a = T(rng.uniform(0, 30)); return {a, T(a + T(rng.uniform(0, 30)))}; }
    }
}

TYPED_TEST(QueryInterval, NearestAndOccludedMatchTheReference) {
    using T = TypeParam;
    const std::uint64_t seed = test_seed();
    for_each_config([&](const Config& cfg) {
        for (int k = 0; k < 12; ++k) {
            Rng rng(seed * 31 + std::uint64_t(k));
            const int counts[] = {1, 7, 8, 9, 17, 40};
            auto scene = builder_for(random_objects(rng, counts[k % 6], Mix(k % 3)), cfg).build();
            ASSERT_TRUE(scene.has_value()) << scene.error();
            const Oracle<T> oracle(*scene, cfg.quadratic);
            const auto ref = make_ref_world<T, T>(*scene, cfg.quadratic);
            const T eps = T(scene->epsilon());
            long allowed = 0;
            for (int p = 0; p < 64; ++p) {
                lanecast::RayPacket<T> rays{};
                lanecast::IntervalPacket<T> iv{};
                std::vector<lanecast::Ray<T>> stream(8);
                std::vector<lanecast::Interval<T>> ivs(8);
                for (int l = 0; l < 8; ++l) {
                    const lanecast::Ray<T> r = to_real<T>(random_ray(rng, *scene));
                    stream[std::size_t(l)] = r;
                    rays.ox[l] = r.ox, rays.oy[l] = r.oy, rays.oz[l] = r.oz, rays.dx[l] = r.dx, rays.dy[l] = r.dy, rays.dz[l] = r.dz;
                    const T root = oracle.same_precision(r).t;
                    ivs[std::size_t(l)] = random_interval<T>(rng, eps, std::isfinite(root) ? root : T(rng.uniform(0, 20)));
                    iv.tmin[l] = ivs[std::size_t(l)].tmin, iv.tmax[l] = ivs[std::size_t(l)].tmax;
                }
                const auto active = lanecast::LaneMask(rng.chance(0.3) ? rng.below(256) : 255);
                lanecast::HitPacket<T> hits, unbounded;
                lanecast::LaneMask occ = 0;
                ASSERT_EQ(scene->intersect(rays, iv, hits, active), lanecast::Status::ok);
                ASSERT_EQ(scene->intersect(rays, unbounded, active), lanecast::Status::ok);
                ASSERT_EQ(scene->occluded(rays, iv, occ, active), lanecast::Status::ok);
                std::vector<lanecast::Hit<T>> shits(8);
                std::vector<std::uint8_t> socc(8, 7);
                ASSERT_EQ(scene->intersect(std::span<const lanecast::Ray<T>>(stream), std::span<const lanecast::Interval<T>>(ivs),
                                           std::span<lanecast::Hit<T>>(shits)), lanecast::Status::ok);
                ASSERT_EQ(scene->occluded(std::span<const lanecast::Ray<T>>(stream), std::span<const lanecast::Interval<T>>(ivs),
                                          std::span<std::uint8_t>(socc)), lanecast::Status::ok);
                for (int l = 0; l < 8; ++l) {
                    const lanecast::Ray<T>& r = stream[std::size_t(l)];
                    const lanecast::Interval<T> in = ivs[std::size_t(l)];
                    const std::string where = "seed " + std::to_string(seed) + " scene " + std::to_string(k) + " packet " +
                                              std::to_string(p) + " lane " + std::to_string(l) + " interval (" +
                                              std::to_string(double(in.tmin)) + ", " + std::to_string(double(in.tmax)) + ")";
                    const bool on = (active >> l) & 1u;
                    const bool bit = (occ >> l) & 1u;
                    if (!on) {
                        EXPECT_TRUE(hits.id[l] == -1 && std::isinf(hits.t[l]) && !bit) << where << ": masked lane";
                        continue;
                    }
                    EXPECT_EQ(bit, hits.t[l] < in.tmax) << where << ": occluded != (nearest t < tmax)";
                    EXPECT_EQ(bool(socc[std::size_t(l)]), shits[std::size_t(l)].t < in.tmax) << where << ": stream occlusion";
                    EXPECT_TRUE(shits[std::size_t(l)].id == hits.id[l] && shits[std::size_t(l)].t == hits.t[l]) << where << ": stream != packet";
                    const scalar_ref::Ray<T> rr({r.ox, r.oy, r.oz}, {r.dx, r.dy, r.dz});
                    const auto sr = ref->hit_bare_bones_objects(rr, in.tmin, in.tmax);
                    const bool shadow = ref->shadow_hit_objects(rr, in.tmin, in.tmax);
                    // Same formulation and precision: ids equal, t within the general-ray ulp bound.
                    const bool same = sr.object_id == hits.id[l] && shadow == bit &&
                                      (sr.object_id < 0 || double(ulp_distance(sr.t, hits.t[l])) <= general_bounds<T>(cfg.quadratic).max);
                    if (same) continue;
                    const lanecast::Hit<T> u = oracle.same_precision(r);
                    if (oracle.ambiguous(r) || u.id != unbounded.id[l] || u.t != unbounded.t[l]) { ++allowed; continue; }
                    ADD_FAILURE() << describe(cfg) << " " << where << ": kernel id " << hits.id[l] << " t " << hits.t[l] << " occluded " << bit
                                  << ", reference id " << sr.object_id << " t " << sr.t << " occluded " << shadow;
                }
            }
            if (k == 0) std::cout << "[measured] " << describe(cfg) << " " << precision_name<T>() << ": " << allowed << " excused rays of 512\n";
            EXPECT_LE(allowed, kMaxExcused) << "rays excused as ambiguous, seed " << seed << " scene " << k;
        }
    });
}

}  // namespace
}  // namespace lctest
