// The packet traversal (kernel/src/bvh/bvh_packet.hpp) on packets whose rays cannot share one
// interval hull, so that the tree is walked ray by ray inside the packet: double directions
// beyond 2^±60 (the box test rescales each such ray), mixed with ordinary ones, in general
// and coherent packets; and rays whose box-space origins overflow float. Same id and t bits as
// brute force.
#include "bvh_scenes.hpp"
#include "packets.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace lctest {
namespace {

void expect_same(const lanecast::HitPacket<double>& a, const lanecast::HitPacket<double>& b, const std::string& at) {
    for (int l = 0; l < 8; ++l) {
        ASSERT_EQ(a.id[l], b.id[l]) << at << " lane " << l << ": brute t " << a.t[l] << ", bvh t " << b.t[l];
        ASSERT_EQ(std::memcmp(&a.t[l], &b.t[l], sizeof(double)), 0) << at << " lane " << l;
    }
}

TEST(BvhPacket, RaysThatCannotShareAHull) {
    for_each_config([&](const Config& c) {
        const std::uint64_t seed = test_seed() ^ 0x4A11ull;
        Rng rng(seed);
        const auto objects = bvh_objects(rng, 2000, 1);
        const ScenePair s = build_pair(objects, c);
        for (int k = 0; k < 512; ++k) {
            const lanecast::Ray<double> base = bvh_ray(rng, objects);
            const std::string at = "seed " + std::to_string(seed) + " packet " + std::to_string(k);
            lanecast::RayPacket<double> fan{};
            for (int l = 0; l < 8; ++l) {
                // Lanes 1, 3, 5, 7 scaled by 2^70 (box scale 2^70), lane 6 by 2^−70, the rest as is.
                const double scale = l % 2 == 1 ? 0x1p70 : l == 6 ? 0x1p-70 : 1.0;
                fan.ox[l] = base.ox, fan.oy[l] = base.oy, fan.oz[l] = base.oz;
                fan.dx[l] = base.dx * (1 + 0.01 * (l % 4)) * scale, fan.dy[l] = base.dy * (1 - 0.01 * (l / 4)) * scale;
                fan.dz[l] = base.dz * scale;
            }
            lanecast::HitPacket<double> a, b;
            ASSERT_EQ(s.brute.intersect(fan, a), lanecast::Status::ok);
            ASSERT_EQ(s.bvh.intersect(fan, b), lanecast::Status::ok);
            expect_same(a, b, at + " fan");
            lanecast::LaneMask oa = 0, ob = 0;
            ASSERT_EQ(s.brute.occluded(fan, oa), lanecast::Status::ok);
            ASSERT_EQ(s.bvh.occluded(fan, ob), lanecast::Status::ok);
            ASSERT_EQ(oa, ob) << at << " fan occluded";
            lanecast::Ray<double> rays[8];
            for (auto& r : rays) r = bvh_ray(rng, objects);
            const auto cp = pack_coherent(rays, base.dx * 0x1p70, base.dy * 0x1p70, base.dz * 0x1p70);
            ASSERT_EQ(s.brute.intersect(cp, a), lanecast::Status::ok);
            ASSERT_EQ(s.bvh.intersect(cp, b), lanecast::Status::ok);
            expect_same(a, b, at + " coherent 2^70");
        }
    });
}

// Rays whose padded origins leave float's range when the boxes' float space is entered: a double
// origin beyond FLT_MAX, a float one within a pad of it. Their ∞ − ∞ slab terms would keep the
// empty slots of a small tree's root (which point back at the root) unless such rays visit
// every occupied child; the walk must end, with brute force's answers, alone, in packets and in
// streams.
TEST(BvhPacket, RaysWhoseBoxSpaceOriginsOverflowFloat) {
    for_each_config([&](const Config& c) {
        std::vector<ObjectDesc> objects;
        Rng rng(test_seed() ^ 0x0F10ull);
        for (int i = 0; i < 20; ++i) objects.push_back(sphere(rng.in_cube(5), 0.5));  // 2 leaves, 6 empty slots
        objects.push_back(sphere({0, 0, 0}, 1));  // on the rays' axis
        const ScenePair s = build_pair(objects, c);
        const lanecast::Ray<double> d_rays[] = {{-1e40, -1e40, -1e40, 1, 1, 1}, {1e39, 0, 0, -1, 0, 0},
                                                {-1e40, 2, 3, 1, 0, 0}};
        for (const auto& r : d_rays) {
            std::vector<lanecast::Ray<double>> rays(8, r);
            std::vector<lanecast::Hit<double>> a(8), b(8);
            ASSERT_EQ(s.brute.intersect(std::span<const lanecast::Ray<double>>(rays), std::span(a)), lanecast::Status::ok);
            ASSERT_EQ(s.bvh.intersect(std::span<const lanecast::Ray<double>>(rays), std::span(b)), lanecast::Status::ok);
            for (int l = 0; l < 8; ++l) ASSERT_EQ(a[std::size_t(l)].id, b[std::size_t(l)].id) << "double ray " << r.ox << " lane " << l;
        }
        const lanecast::Ray<float> f_rays[] = {{3.4e38f, 0, 0, -1, 0, 0}, {-3.4e38f, 0.1f, 0.2f, 1, 0, 0},
                                               {3.4e38f, 3.4e38f, 0, -1, -1, 0}};
        for (const auto& r : f_rays) {
            std::vector<lanecast::Ray<float>> rays(8, r);
            std::vector<lanecast::Hit<float>> a(8), b(8);
            ASSERT_EQ(s.brute.intersect(std::span<const lanecast::Ray<float>>(rays), std::span(a)), lanecast::Status::ok);
            ASSERT_EQ(s.bvh.intersect(std::span<const lanecast::Ray<float>>(rays), std::span(b)), lanecast::Status::ok);
            for (int l = 0; l < 8; ++l) {
                ASSERT_EQ(a[std::size_t(l)].id, b[std::size_t(l)].id) << "float ray " << r.ox << " lane " << l;
                ASSERT_EQ(std::memcmp(&a[std::size_t(l)].t, &b[std::size_t(l)].t, sizeof(float)), 0) << "float ray " << r.ox;
            }
        }
    });
}

}  // namespace
}  // namespace lctest
