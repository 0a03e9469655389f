// The Status of every query form on each refused input, and which check wins when several
// apply: spans are measured first, then the precision; streams check the precision, then
// answer an empty stream, then refuse null pointers. Pins the dispatch in scene.cpp.
#include "packets.hpp"
#include "random_scene.hpp"

#include <cstdint>

namespace lctest {
namespace {

using lanecast::Hit;
using lanecast::Interval;
using lanecast::IntervalPacket;
using lanecast::LaneMask;
using lanecast::Ray;
using lanecast::RayStream;
using lanecast::Status;

template <class T>
class SemanticsQueryStatus : public ::testing::Test {};
TYPED_TEST_SUITE(SemanticsQueryStatus, RealTypes, RealTypeNames);

// The scene built with (`with` true) or without precision T.
template <class T>
lanecast::Scene status_scene(const Config& c, bool with) {
    const bool f32 = sizeof(T) == sizeof(float);
    const auto p = with == f32 ? lanecast::Precisions::float_only : lanecast::Precisions::double_only;
    auto scene = builder_for({sphere({0, 0, 0}, 1)}, c).build(p);
    EXPECT_TRUE(scene.has_value()) << scene.error();
    return *scene;
}

template <class T>
IntervalPacket<T> open_intervals() {
    IntervalPacket<T> iv{};
    for (int l = 0; l < lanecast::kPacketSize; ++l) iv.tmin[l] = T(0), iv.tmax[l] = T(1e9);
    return iv;
}

TYPED_TEST(SemanticsQueryStatus, PacketsWithoutThePrecisionClearTheirOutputs) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        const lanecast::Scene scene = status_scene<T>(c, false);
        Ray<T> rays[8];
        for (Ray<T>& r : rays) r = {0, 0, 5, 0, 0, -1};
        const IntervalPacket<T> iv = open_intervals<T>();
        lanecast::HitGeometry<T> g{};
        g.px[0] = T(42);
        auto cleared = [](const lanecast::HitPacket<T>& h) {
            for (int l = 0; l < lanecast::kPacketSize; ++l)
                if (h.id[l] != -1 || h.t[l] != std::numeric_limits<T>::infinity()) return false;
            return true;
        };
        lanecast::HitPacket<T> h = garbage_hits<T>();
        EXPECT_EQ(scene.intersect(pack(rays), h, lanecast::kAllLanes, &g), Status::unsupported_precision);
        EXPECT_TRUE(cleared(h));
        h = garbage_hits<T>();
        EXPECT_EQ(scene.intersect(pack(rays), iv, h, lanecast::kAllLanes, &g), Status::unsupported_precision);
        EXPECT_TRUE(cleared(h));
        h = garbage_hits<T>();
        EXPECT_EQ(scene.intersect(pack_coherent(rays, T(0), T(0), T(-1)), h, lanecast::kAllLanes, &g),
                  Status::unsupported_precision);
        EXPECT_TRUE(cleared(h));
        EXPECT_EQ(g.px[0], T(42)) << "no geometry without hits";
        LaneMask occ = 0xFF;
        EXPECT_EQ(scene.occluded(pack(rays), occ), Status::unsupported_precision);
        EXPECT_EQ(occ, LaneMask(0));
        occ = 0xFF;
        EXPECT_EQ(scene.occluded(pack(rays), iv, occ), Status::unsupported_precision);
        EXPECT_EQ(occ, LaneMask(0));
    });
}

TYPED_TEST(SemanticsQueryStatus, SpansAreMeasuredBeforeThePrecision) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        for (const bool with : {true, false}) {
            const lanecast::Scene scene = status_scene<T>(c, with);
            const std::vector<Ray<T>> rays(3, Ray<T>{0, 0, 5, 0, 0, -1});
            const std::span<const Ray<T>> r(rays);
            std::vector<Hit<T>> hits2(2), hits3(3);
            std::vector<Interval<T>> iv2(2), iv3(3);
            std::vector<std::uint8_t> occ2(2), occ3(3);
            EXPECT_EQ(scene.intersect(r, std::span<Hit<T>>(hits2)), Status::size_mismatch);
            EXPECT_EQ(scene.intersect(r, std::span<const Interval<T>>(iv3), std::span<Hit<T>>(hits2)), Status::size_mismatch);
            EXPECT_EQ(scene.intersect(r, std::span<const Interval<T>>(iv2), std::span<Hit<T>>(hits3)), Status::size_mismatch);
            EXPECT_EQ(scene.occluded(r, std::span<std::uint8_t>(occ2)), Status::size_mismatch);
            EXPECT_EQ(scene.occluded(r, std::span<const Interval<T>>(iv3), std::span<std::uint8_t>(occ2)), Status::size_mismatch);
            EXPECT_EQ(scene.occluded(r, std::span<const Interval<T>>(iv2), std::span<std::uint8_t>(occ3)), Status::size_mismatch);
            const Status matched = with ? Status::ok : Status::unsupported_precision;
            EXPECT_EQ(scene.intersect(r, std::span<Hit<T>>(hits3)), matched);
            EXPECT_EQ(scene.intersect(r, std::span<const Interval<T>>(iv3), std::span<Hit<T>>(hits3)), matched);
            EXPECT_EQ(scene.occluded(r, std::span<std::uint8_t>(occ3)), matched);
            EXPECT_EQ(scene.occluded(r, std::span<const Interval<T>>(iv3), std::span<std::uint8_t>(occ3)), matched);
        }
    });
}

TYPED_TEST(SemanticsQueryStatus, EmptySpansAnswerWithoutPointers) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        for (const bool with : {true, false}) {
            const lanecast::Scene scene = status_scene<T>(c, with);
            const Status want = with ? Status::ok : Status::unsupported_precision;
            EXPECT_EQ(scene.intersect(std::span<const Ray<T>>(), std::span<Hit<T>>()), want);
            EXPECT_EQ(scene.intersect(std::span<const Ray<T>>(), std::span<const Interval<T>>(), std::span<Hit<T>>()), want);
            EXPECT_EQ(scene.occluded(std::span<const Ray<T>>(), std::span<std::uint8_t>()), want);
            EXPECT_EQ(scene.occluded(std::span<const Ray<T>>(), std::span<const Interval<T>>(), std::span<std::uint8_t>()),
                      want);
        }
    });
}

TYPED_TEST(SemanticsQueryStatus, StreamsCheckPrecisionThenCountThenPointers) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        for (const bool with : {true, false}) {
            const lanecast::Scene scene = status_scene<T>(c, with);
            const Status refused = with ? Status::invalid_argument : Status::unsupported_precision;
            const Ray<T> ray{0, 0, 5, 0, 0, -1};
            std::uint8_t occ = 7;
            const lanecast::HitStream<T> none{};
            EXPECT_EQ(scene.intersect(RayStream<T>{}, none), with ? Status::ok : Status::unsupported_precision);
            EXPECT_EQ(scene.occluded(RayStream<T>{}, nullptr), with ? Status::ok : Status::unsupported_precision);
            const RayStream<T> no_origin{nullptr, &ray.dx, 1, 6}, no_direction{&ray.ox, nullptr, 1, 6};
            EXPECT_EQ(scene.intersect(no_origin, none), refused);
            EXPECT_EQ(scene.intersect(no_direction, none), refused);
            EXPECT_EQ(scene.occluded(no_origin, &occ), refused);
            EXPECT_EQ(scene.occluded(no_direction, &occ), refused);
            EXPECT_EQ(scene.occluded(RayStream<T>{&ray.ox, &ray.dx, 1, 6}, nullptr), refused);
            EXPECT_EQ(occ, 7) << "nothing is written when refused";
        }
    });
}

}  // namespace
}  // namespace lctest
