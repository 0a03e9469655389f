// Directions whose d·d is not a normal number (docs/design.md §5, §8; kernel/src/query/traverse.hpp): the
// kernel rescales such a lane by 2^-k (k = exponent of its largest component), which is exact,
// so t comes back exactly; a direction whose largest component is subnormal stays a miss. Every
// entry point (RayPacket, CoherentPacket, stream), ISA and formulation; float and double; lanes
// that need rescaling mixed with ordinary, NaN, zero-direction and inactive lanes.
#include "packets.hpp"
#include "tally.hpp"
#include "test_config.hpp"

#include <cmath>
#include <limits>

namespace lctest {
namespace {

using lanecast::Ray;

template <class T>
class SemanticsRescale : public ::testing::Test {};
TYPED_TEST_SUITE(SemanticsRescale, RealTypes, RealTypeNames);

// Unit sphere at the origin; every ray starts at (0, 0, 3) and points at it along −z with
// |d| = 2^e, so the entry root is t = 2·2^-e exactly.
template <class T>
struct Lane {
    const char* name;
    Ray<T> ray;
    int id;
    T t;
};

template <class T>
std::vector<Lane<T>> lanes() {
    constexpr bool f = sizeof(T) == sizeof(float);
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    const T tiny = f ? T(0x1p-70) : T(0x1p-540);   // d·d underflows to 0
    const T huge = f ? T(0x1p70) : T(0x1p520);     // d·d overflows to +inf
    const T sub = std::numeric_limits<T>::denorm_min() * T(1024);  // largest component subnormal
    return {
        {"ordinary |d| = 1", {0, 0, 3, 0, 0, -1}, 0, T(2)},
        {"tiny |d| (d·d = 0)", {0, 0, 3, 0, 0, -tiny}, 0, T(2) / tiny},
        {"huge |d| (d·d = inf)", {0, 0, 3, 0, 0, -huge}, 0, T(2) / huge},
        {"largest component subnormal: miss", {0, 0, 3, sub, sub, -sub}, -1, inf},
        {"NaN origin: miss", {nan, 0, 3, 0, 0, -1}, -1, inf},
        {"zero direction: miss", {0, 0, 3, 0, 0, 0}, -1, inf},
        {"tiny |d|, tangent (Δ = 0)", {1, 0, 3, 0, 0, -tiny}, 0, T(3) / tiny},
        {"huge |d| mixed signs", {0, 3, 0, 0, -huge, 0}, 0, T(2) / huge},
    };
}

template <class T>
void expect_hit(const lanecast::Hit<T>& got, const Lane<T>& want, const std::string& where) {
    EXPECT_EQ(got.id, want.id) << where << ": " << want.name;
    EXPECT_EQ(got.t, want.t) << where << ": " << want.name;
}

// Epsilon 0 so that the huge lanes' t = 2^-69 (float) is not below it; the tiny lanes would
// pass any epsilon (it is rescaled with them).
TYPED_TEST(SemanticsRescale, MixedLanesAreAnsweredExactlyOnEveryEntryPoint) {
    using T = TypeParam;
    const std::vector<Lane<T>> all = lanes<T>();
    for_each_config([&](const Config& c) {
        auto scene = lanecast::SceneBuilder()
                         .add(lanecast::SphereDesc{{0, 0, 0}, 1, {1, 1, 1}})
                         .epsilon(0)
                         .isa(c.isa)
                         .quadratic(c.quadratic)
                         .build();
        ASSERT_TRUE(scene.has_value()) << scene.error();
        Ray<T> rays[8];
        for (int l = 0; l < 8; ++l) rays[l] = all[std::size_t(l)].ray;
        for (const lanecast::LaneMask mask : {lanecast::kAllLanes, lanecast::LaneMask(0x5A), lanecast::LaneMask(0xA5)}) {
            lanecast::HitPacket<T> h = garbage_hits<T>();
            ASSERT_EQ(scene->intersect(pack(rays), h, mask), lanecast::Status::ok);
            for (int l = 0; l < 8; ++l) {
                const std::string where = "RayPacket mask " + std::to_string(mask) + " lane " + std::to_string(l);
                if ((mask >> l) & 1u) expect_hit(lane(h, l), all[std::size_t(l)], where);
                else check_inactive(h.t[l], h.id[l], where);
            }
        }
        const auto stream = via_stream<T>(*scene, std::span<const Ray<T>>(rays, 8));
        for (int l = 0; l < 8; ++l) expect_hit(stream[std::size_t(l)], all[std::size_t(l)], "stream lane " + std::to_string(l));
        // CoherentPacket: the direction is shared, so each lane kind is its own packet; the
        // other seven lanes are ordinary origins that must come out as the same direction's hit.
        for (const Lane<T>& one : all) {
            if (std::isnan(one.ray.ox)) continue;
            Ray<T> same[8];
            for (auto& r : same) r = one.ray;
            lanecast::HitPacket<T> h = garbage_hits<T>();
            ASSERT_EQ(scene->intersect(pack_coherent(same, one.ray.dx, one.ray.dy, one.ray.dz), h), lanecast::Status::ok);
            for (int l = 0; l < 8; ++l) expect_hit(lane(h, l), one, "CoherentPacket lane " + std::to_string(l));
        }
    });
}

// The scene epsilon is rescaled with the lane (ε·2^k): a tiny direction whose root lies exactly
// at the epsilon in the caller's units is rejected, one just beyond is accepted.
TYPED_TEST(SemanticsRescale, EpsilonScalesWithTheLane) {
    using T = TypeParam;
    const T tiny = sizeof(T) == sizeof(float) ? T(0x1p-70) : T(0x1p-540);
    const T eps = T(0x1p-10);
    for_each_config([&](const Config& c) {
        auto scene = lanecast::SceneBuilder()
                         .add(lanecast::PlaneDesc{{0, 0, 0}, {0, 0, 1}, {1, 1, 1}})
                         .epsilon(double(eps))
                         .isa(c.isa)
                         .quadratic(c.quadratic)
                         .build();
        ASSERT_TRUE(scene.has_value()) << scene.error();
        // o_z = ε·tiny: t = ε exactly (rejected); o_z = 2ε·tiny: t = 2ε (accepted).
        const Ray<T> at{0, 0, eps * tiny, 0, 0, -tiny}, above{0, 0, 2 * eps * tiny, 0, 0, -tiny};
        const auto h = via_stream<T>(*scene, std::vector<Ray<T>>{at, above});
        EXPECT_EQ(h[0].id, -1) << "root exactly at the rescaled epsilon";
        EXPECT_EQ(h[1].id, 0);
        EXPECT_EQ(h[1].t, 2 * eps);
    });
}

}  // namespace
}  // namespace lctest
