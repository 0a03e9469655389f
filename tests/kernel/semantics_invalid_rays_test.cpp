// NaN or ±inf in any ray component, or a zero direction: that lane misses and the other
// lanes are unaffected (docs/design.md §5), in every lane of every entry point.
#include "packets.hpp"
#include "random_scene.hpp"
#include "ulp.hpp"

#include <array>
#include <limits>

namespace lctest {
namespace {

using lanecast::Hit;
using lanecast::Ray;
using lanecast::Scene;

template <class T>
class SemanticsInvalidRays : public ::testing::Test {};
TYPED_TEST_SUITE(SemanticsInvalidRays, RealTypes, RealTypeNames);

// Scenes that the valid version of every bad ray hits: a sphere, a plane, and both.
std::vector<std::vector<ObjectDesc>> hit_scenes() {
    const ObjectDesc s = sphere({0, 0, 0}, 5), p = plane({0, 0, -20}, {0, 0.1, 1});
    return {{s}, {p}, {p, s}};
}

// A ray that hits every scene of hit_scenes().
template <class T>
Ray<T> base_ray() {
    return {T(0.5), T(0.25), T(20), T(0), T(0.125), T(-1)};
}

// The base ray with one component replaced by NaN or ±inf, or its direction zeroed.
template <class T>
std::vector<std::pair<std::string, Ray<T>>> bad_rays() {
    const Ray<T> base = base_ray<T>();
    std::vector<std::pair<std::string, Ray<T>>> out;
    const char* names[6] = {"ox", "oy", "oz", "dx", "dy", "dz"};
    for (int k = 0; k < 6; ++k) {
        for (const T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                            -std::numeric_limits<T>::infinity()}) {
            Ray<T> r = base;
            T* c[6] = {&r.ox, &r.oy, &r.oz, &r.dx, &r.dy, &r.dz};
            *c[k] = bad;
            out.emplace_back(std::string(names[k]) + " = " + std::to_string(double(bad)), r);
        }
    }
    out.emplace_back("zero direction", Ray<T>{base.ox, base.oy, base.oz, 0, 0, 0});
    out.emplace_back("negative-zero direction", Ray<T>{base.ox, base.oy, base.oz, -T(0), T(0), -T(0)});
    return out;
}

bool same(const Hit<float>& a, const Hit<float>& b) { return a.id == b.id && same_bits(a.t, b.t); }
bool same(const Hit<double>& a, const Hit<double>& b) { return a.id == b.id && same_bits(a.t, b.t); }

TYPED_TEST(SemanticsInvalidRays, LaneMissesOthersUnaffected) {
    using T = TypeParam;
    for_each_config([&](const Config& config) {
        for (const auto& objects : hit_scenes()) {
            auto scene = builder_for(objects, config).build();
            ASSERT_TRUE(scene.has_value()) << scene.error();
            Rng rng(test_seed());
            std::vector<Ray<T>> filler;
            for (int i = 0; i < 17; ++i) filler.push_back(to_real<T>(random_ray(rng, *scene)));
            const std::vector<Hit<T>> alone = via_stream<T>(*scene, filler);
            ASSERT_GE(via_stream<T>(*scene, std::vector<Ray<T>>{base_ray<T>()})[0].id, 0) << "the base ray must hit";
            for (const auto& [what, bad] : bad_rays<T>()) {
                SCOPED_TRACE(what + " in scene of " + std::to_string(objects.size()) + " objects");
                for (std::size_t p = 0; p < filler.size(); ++p) {
                    std::vector<Ray<T>> rays = filler;
                    rays[p] = bad;
                    for (const bool stream : {false, true}) {
                        const std::vector<Hit<T>> got = stream ? via_stream<T>(*scene, rays) : via_packets<T>(*scene, rays);
                        for (std::size_t i = 0; i < rays.size(); ++i) {
                            const std::string where = std::string(stream ? "stream" : "RayPacket") + " bad ray at " +
                                                      std::to_string(p) + ", ray " + std::to_string(i);
                            if (i == p) EXPECT_TRUE(same(got[i], Hit<T>{})) << where << ": id " << got[i].id;
                            else EXPECT_TRUE(same(got[i], alone[i])) << where;
                        }
                    }
                }
            }
        }
    });
}

TYPED_TEST(SemanticsInvalidRays, CoherentBadOriginOrDirection) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    for_each_config([&](const Config& config) {
        for (const auto& objects : hit_scenes()) {
            auto scene = builder_for(objects, config).build();
            ASSERT_TRUE(scene.has_value()) << scene.error();
            lanecast::CoherentPacket<T> good{};
            for (int l = 0; l < 8; ++l) good.ox[l] = T(0.25) * T(l), good.oy[l] = T(-0.5), good.oz[l] = T(20);
            lanecast::HitPacket<T> alone = garbage_hits<T>();
            ASSERT_EQ(scene->intersect(good, alone), lanecast::Status::ok);
            for (int l = 0; l < 8; ++l) ASSERT_GE(alone.id[l], 0) << "the valid packet must hit";
            // A bad origin component in lane p.
            for (int k = 0; k < 3; ++k)
                for (const T bad : {nan, inf, -inf})
                    for (int p = 0; p < 8; ++p) {
                        lanecast::CoherentPacket<T> c = good;
                        (k == 0 ? c.ox : k == 1 ? c.oy : c.oz)[p] = bad;
                        lanecast::HitPacket<T> h = garbage_hits<T>();
                        ASSERT_EQ(scene->intersect(c, h), lanecast::Status::ok);
                        for (int l = 0; l < 8; ++l) {
                            const Hit<T> want = l == p ? Hit<T>{} : lane(alone, l);
                            EXPECT_TRUE(same(lane(h, l), want)) << "origin component " << k << " = " << bad << " in lane "
                                                                << p << ", lane " << l;
                        }
                    }
            // A bad shared direction: every lane misses.
            for (const auto& [dx, dy, dz] : {std::array<T, 3>{nan, 0, -1}, {0, nan, -1}, {0, 0, nan}, {inf, 0, -1},
                                             {0, -inf, -1}, {0, 0, -inf}, {0, 0, 0}}) {
                lanecast::CoherentPacket<T> c = good;
                c.dx = dx, c.dy = dy, c.dz = dz;
                lanecast::HitPacket<T> h = garbage_hits<T>();
                ASSERT_EQ(scene->intersect(c, h), lanecast::Status::ok);
                for (int l = 0; l < 8; ++l)
                    EXPECT_TRUE(same(lane(h, l), Hit<T>{})) << "direction (" << dx << ", " << dy << ", " << dz
                                                            << "), lane " << l;
            }
        }
    });
}

}  // namespace
}  // namespace lctest
