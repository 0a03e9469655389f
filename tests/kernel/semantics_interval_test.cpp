// Per-ray intervals and occlusion (docs/design.md §14), named cases with exact answers: a ray
// from (0, 0, 10) along −z meets the unit sphere at the origin at t = 9 and t = 11 (exact in
// float and double), and the plane z = −5 at t = 15. Every entry point, brute force and BVH.
#include "test_config.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <span>

namespace lctest {
namespace {

template <class T>
class IntervalCases : public ::testing::Test {};
TYPED_TEST_SUITE(IntervalCases, RealTypes, RealTypeNames);

struct Case {
    const char* name;
    double tmin, tmax;
    int id;      // expected id (-1 miss)
    double t;    // expected t
};

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const Case kCases[] = {
    {"default interval: entry root", 1e-6, kInf, 0, 9},
    {"tmax exactly at the entry root is exclusive", 1e-6, 9, -1, kInf},
    {"tmax just past the entry root", 1e-6, 9.5, 0, 9},
    {"tmin exactly at the entry root: the exit root", 9, kInf, 0, 11},
    {"tmin between the roots: the exit root", 10, kInf, 0, 11},
    {"tmin between, tmax below the exit root", 10, 10.5, -1, kInf},
    {"tmin at the exit root: the plane behind", 11, kInf, 1, 15},
    {"tmin past the sphere, tmax exactly at the plane", 12, 15, -1, kInf},
    {"tmax = 0", 1e-6, 0, -1, kInf},
    {"tmin = tmax", 9.5, 9.5, -1, kInf},
    {"tmin > tmax", 12, 10, -1, kInf},
    {"NaN tmin", kNaN, kInf, -1, kInf},
    {"NaN tmax", 1e-6, kNaN, -1, kInf},
    {"negative tmin accepts roots behind the origin", -kInf, kInf, 0, 9},
    {"huge tmax", 1e-6, 1e300, 0, 9},
};

template <class T>
void check_scene(const lanecast::Scene& scene) {
    for (const Case& c : kCases) {
        SCOPED_TRACE(std::string(c.name) + " | " + scene.describe());
        const T tmin = T(c.tmin), tmax = c.tmax > 1e300 ? std::numeric_limits<T>::max() : T(c.tmax);
        const lanecast::Ray<T> ray{0, 0, 10, 0, 0, -1};
        const lanecast::Interval<T> iv{tmin, tmax};
        lanecast::Hit<T> hit;
        std::uint8_t occ = 2;
        ASSERT_EQ(scene.intersect(std::span(&ray, 1), std::span(&iv, 1), std::span(&hit, 1)), lanecast::Status::ok);
        EXPECT_EQ(hit.id, c.id);
        EXPECT_EQ(hit.t, T(c.t));
        ASSERT_EQ(scene.occluded(std::span(&ray, 1), std::span(&iv, 1), std::span(&occ, 1)), lanecast::Status::ok);
        EXPECT_EQ(occ, c.id >= 0 ? 1 : 0);
        lanecast::RayPacket<T> p{};
        lanecast::IntervalPacket<T> ip{};
        for (int l = 0; l < 8; ++l) p.oz[l] = 10, p.dz[l] = -1, ip.tmin[l] = tmin, ip.tmax[l] = tmax;
        lanecast::HitPacket<T> h;
        ASSERT_EQ(scene.intersect(p, ip, h, lanecast::LaneMask(0x5A)), lanecast::Status::ok);
        lanecast::LaneMask om = 0xFF;
        ASSERT_EQ(scene.occluded(p, ip, om, lanecast::LaneMask(0x5A)), lanecast::Status::ok);
        for (int l = 0; l < 8; ++l) {
            const bool on = (0x5A >> l) & 1;
            EXPECT_EQ(h.id[l], on ? c.id : -1) << "lane " << l;
            EXPECT_EQ(h.t[l], on ? T(c.t) : std::numeric_limits<T>::infinity()) << "lane " << l;
            EXPECT_EQ((om >> l) & 1, on && c.id >= 0 ? 1 : 0) << "lane " << l;
        }
        const lanecast::RayStream<T> rs{&ray.ox, &ray.dx, 1, 6, &tmin, &tmax};
        T t = 0;
        std::int32_t id = 7;
        ASSERT_EQ(scene.intersect(rs, lanecast::HitStream<T>{&t, &id}), lanecast::Status::ok);
        EXPECT_EQ(id, c.id);
        EXPECT_EQ(t, T(c.t));
    }
}

TYPED_TEST(IntervalCases, SphereThenPlane) {
    for_each_config([](const Config& cfg) {
        for (const lanecast::Accel a : {lanecast::Accel::none, lanecast::Accel::bvh}) {
            auto scene = lanecast::SceneBuilder()
                             .isa(cfg.isa)
                             .quadratic(cfg.quadratic)
                             .accel(a)
                             .add(lanecast::SphereDesc{{0, 0, 0}, 1.0, {1, 0, 0}})
                             .add(lanecast::PlaneDesc{{0, 0, -5}, {0, 0, 1}, {0, 1, 0}})
                             .build();
            ASSERT_TRUE(scene) << scene.error();
            check_scene<TypeParam>(*scene);
        }
    });
}

// Without an interval the occlusion of a ray equals "the nearest hit exists".
TYPED_TEST(IntervalCases, OcclusionWithoutInterval) {
    using T = TypeParam;
    auto scene = lanecast::SceneBuilder().add(lanecast::SphereDesc{{0, 0, 0}, 1.0, {}}).build();
    ASSERT_TRUE(scene);
    lanecast::RayPacket<T> p{};
    for (int l = 0; l < 8; ++l) p.ox[l] = T(l) * T(0.25), p.oz[l] = 10, p.dz[l] = -1;  // lanes 0..4 hit (x <= 1)
    lanecast::LaneMask om = 0;
    ASSERT_EQ(scene->occluded(p, om), lanecast::Status::ok);
    EXPECT_EQ(om, 0x1F);
    ASSERT_EQ(scene->occluded(p, om, lanecast::LaneMask(0x0F)), lanecast::Status::ok);
    EXPECT_EQ(om, 0x0F);
}

}  // namespace
}  // namespace lctest
