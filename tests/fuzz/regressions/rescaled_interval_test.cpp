// Found by fuzz_kernel_diff: a ray whose |d|² is not a normal number is solved with d·2^−k and
// its t' scaled back by 2^−k. The interval used to be scaled by 2^k, so a t' inside it could be
// reported as a t outside: t = 0 with tmin = 0 (underflow; found with d.x = 1.8e199 and a plane
// through subnormal points), or t = inf with an id (overflow, tiny d). Fixed by exact scaled
// bounds (kernel/src/geometry/scaled_bounds.hpp). Input: tests/fuzz/corpus/kernel/regression-rescaled-root-underflow.
#include <lanecast/lanecast.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using lanecast::PlaneDesc;
using lanecast::Ray;

/// One plane through `point` with normal (1, 1, 1) or (1, 0, 0), epsilon 0.
lanecast::Scene plane_scene(lanecast::Vec3 point, lanecast::Vec3 normal) {
    return lanecast::SceneBuilder().epsilon(0).add(PlaneDesc{point, normal}).build(lanecast::Precisions::double_only).value();
}

/// The stream answer and the packet occlusion answer for one ray.
std::pair<lanecast::Hit<double>, bool> ask(const lanecast::Scene& s, const Ray<double>& ray) {
    lanecast::Hit<double> hit;
    EXPECT_EQ(s.intersect(std::span<const Ray<double>>(&ray, 1), std::span<lanecast::Hit<double>>(&hit, 1)),
              lanecast::Status::ok);
    lanecast::RayPacket<double> p{};
    p.ox[0] = ray.ox, p.oy[0] = ray.oy, p.oz[0] = ray.oz, p.dx[0] = ray.dx, p.dy[0] = ray.dy, p.dz[0] = ray.dz;
    lanecast::LaneMask occ = 0;
    EXPECT_EQ(s.occluded(p, occ, lanecast::lanes_first(1)), lanecast::Status::ok);
    return {hit, occ != 0};
}

TEST(FuzzRegression, RescaledRootThatUnderflowsToTminIsAMiss) {
    const double sub = 18 * std::numeric_limits<double>::denorm_min();
    const auto [hit, occluded] = ask(plane_scene({sub, sub, sub}, {1, 1, 1}), {0, 0, 0, 0x1.9696969690701p+663, 0x1.a5a4p+8, 0x1.85a4p+8});
    EXPECT_EQ(hit.id, -1);  // t = (a − o)·n / (d·n) underflows to 0, which is not > tmin = 0
    EXPECT_EQ(hit.t, std::numeric_limits<double>::infinity());
    EXPECT_FALSE(occluded);
}

TEST(FuzzRegression, RescaledRootThatOverflowsIsAMiss) {
    const auto [hit, occluded] = ask(plane_scene({1e10, 0, 0}, {1, 0, 0}), {0, 0, 0, 1e-300, 0, 0});
    EXPECT_EQ(hit.id, -1);  // t = 1e310 is not < +inf
    EXPECT_EQ(hit.t, std::numeric_limits<double>::infinity());
    EXPECT_FALSE(occluded);
}

TEST(FuzzRegression, RescaledRootInRangeIsExact) {
    const auto [hit, occluded] = ask(plane_scene({1, 0, 0}, {1, 0, 0}), {0, 0, 0, 0x1p700, 0, 0});
    EXPECT_EQ(hit.id, 0);
    EXPECT_EQ(hit.t, 0x1p-700);
    EXPECT_TRUE(occluded);
}

}  // namespace
