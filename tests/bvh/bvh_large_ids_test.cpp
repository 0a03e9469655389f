// Ids beyond float's integers (docs/design.md §12): a float scene of 2^24 + 10 spheres, built
// with its BVH, answers ids 2^24 … 2^24 + 9 exactly (float would round 2^24 + 1 to 2^24).
// Heavy (about 6 GB and half a minute): labelled `heavy`, left out of the sanitizer run.
#include <lanecast/lanecast.hpp>

#include <gtest/gtest.h>

#include <cstdint>

namespace {

constexpr int kSide = 256;  // a 256³ grid of spheres (2^24), spacing 2, radius 0.5: exact in float
constexpr std::int32_t kGrid = kSide * kSide * kSide;

TEST(BvhLargeIds, FloatSceneBeyondTwoToTheTwentyFour) {
    lanecast::SceneBuilder b;
    b.reserve(std::size_t(kGrid) + 10);
    for (int z = 0; z < kSide; ++z)
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x) b.add(lanecast::SphereDesc{{2.0 * x, 2.0 * y, 2.0 * z}, 0.5, {1, 1, 1}});
    for (int j = 0; j < 10; ++j) b.add(lanecast::SphereDesc{{2.0 * j, 0, 2.0 * kSide}, 0.5, {1, 0, 0}});
    auto scene = b.build(lanecast::Precisions::float_only);
    ASSERT_TRUE(scene) << scene.error();
    ASSERT_EQ(scene->accel(), lanecast::Accel::bvh) << scene->describe();
    lanecast::RayPacket<float> p{};
    for (int l = 0; l < 8; ++l) p.ox[l] = 2.0f * float(l), p.oy[l] = 0, p.oz[l] = 1000, p.dz[l] = -1;
    lanecast::HitPacket<float> h;
    ASSERT_EQ(scene->intersect(p, h), lanecast::Status::ok);
    for (int l = 0; l < 8; ++l) {
        EXPECT_EQ(h.id[l], kGrid + l) << "lane " << l;
        EXPECT_EQ(h.t[l], 1000.0f - 512.0f - 0.5f) << "lane " << l;
    }
    // One column over (y = 2) the top grid layer answers: id = x + 256·(1 + 256·255).
    std::vector<lanecast::Ray<float>> rays;
    for (int j = 0; j < 10; ++j) rays.push_back({2.0f * float(j), 2, 1000, 0, 0, -1});
    rays.push_back({18, 0, 1000, 0, 0, -1});
    std::vector<lanecast::Hit<float>> hits(rays.size());
    ASSERT_EQ(scene->intersect(std::span<const lanecast::Ray<float>>(rays), std::span(hits)), lanecast::Status::ok);
    for (int j = 0; j < 10; ++j) EXPECT_EQ(hits[std::size_t(j)].id, j + kSide * (1 + kSide * (kSide - 1))) << "ray " << j;
    EXPECT_EQ(hits[10].id, kGrid + 9);
    lanecast::LaneMask occluded = 0;
    ASSERT_EQ(scene->occluded(p, occluded), lanecast::Status::ok);
    EXPECT_EQ(occluded, lanecast::kAllLanes);
}

}  // namespace
