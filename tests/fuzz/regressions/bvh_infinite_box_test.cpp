// Found by fuzz_kernel_diff: a double-only scene with a sphere beyond float's range (centre
// 1e180, or FLT_MAX) has an infinite float box, whose centroid was inf or NaN; the BVH build
// then binned it with int(NaN) (undefined; in Release an out-of-range bin index). Fixed in
// kernel/src/bvh/bvh_build.cpp (finite centroids, binning in double). The fuzzer's
// input: tests/fuzz/corpus/kernel/regression-bvh-infinite-float-box.
#include <lanecast/lanecast.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace {

using lanecast::Accel;
using lanecast::SphereDesc;

lanecast::Scene scene(Accel accel) {
    lanecast::SceneBuilder b;
    b.accel(accel);
    b.add(SphereDesc{{0, 0, 0}, 1});
    b.add(SphereDesc{{0, 1e180, 0}, 1});
    b.add(SphereDesc{{double(std::numeric_limits<float>::max()), 0, 0}, 1});
    for (int i = 0; i < 30; ++i) b.add(SphereDesc{{4.0 * i, -8, 0}, 1});
    const auto s = b.build(lanecast::Precisions::double_only);
    EXPECT_TRUE(s) << s.error();
    return s.value();
}

TEST(FuzzRegression, BvhOverSpheresBeyondFloatRange) {
    for (const Accel accel : {Accel::none, Accel::bvh}) {
        const lanecast::Scene s = scene(accel);
        EXPECT_EQ(s.accel(), accel);
        const lanecast::Ray<double> rays[4] = {{0, 0, 5, 0, 0, -1},
                                               {0, 1e180, 10, 0, 0, -1},
                                               {double(std::numeric_limits<float>::max()), 0, 3, 0, 0, -1},
                                               {8, -8, 7, 0, 0, -2}};
        lanecast::Hit<double> hits[4];
        ASSERT_EQ(s.intersect(std::span<const lanecast::Ray<double>>(rays), std::span<lanecast::Hit<double>>(hits)),
                  lanecast::Status::ok);
        EXPECT_EQ(hits[0].id, 0);
        EXPECT_EQ(hits[0].t, 4.0);
        EXPECT_EQ(hits[1].id, 1);
        EXPECT_EQ(hits[1].t, 9.0);
        EXPECT_EQ(hits[2].id, 2);
        EXPECT_EQ(hits[2].t, 2.0);
        EXPECT_EQ(hits[3].id, 5);
        EXPECT_EQ(hits[3].t, 3.0);
    }
}

}  // namespace
