// The named cases of docs/design.md §5 with exact expected id and t, both precisions, both
// formulations, every ISA, each case in every lane position (the other lanes hold random valid
// rays, whose answers must not change), through all three entry points. Directions are also
// scaled by 2 and 1/2 (unnormalized d: t scales exactly by 1/2 and 2).
#include "named_cases.hpp"
#include "packets.hpp"
#include "rng.hpp"
#include "ulp.hpp"

namespace lctest {
namespace {

using lanecast::Hit;
using lanecast::Ray;
using lanecast::Scene;

template <class T>
class SemanticsCases : public ::testing::Test {};
TYPED_TEST_SUITE(SemanticsCases, RealTypes, RealTypeNames);

template <class T>
void expect_case(const NamedCase<T>& c, Hit<T> got, T t, const std::string& where) {
    EXPECT_EQ(got.id, c.id) << where;
    EXPECT_EQ(got.t, t) << where;
}

template <class T>
Ray<T> with_direction(Ray<T> r, T dx, T dy, T dz) {
    r.dx = dx, r.dy = dy, r.dz = dz;
    return r;
}

// The case ray in each of the 8 lanes of a RayPacket; the other lanes must give what they
// give without it.
template <class T>
void check_packet(const Scene& scene, const NamedCase<T>& c, const Ray<T>& ray, T t, Rng& rng) {
    Ray<T> filler[8];
    for (auto& r : filler) r = to_real<T>(random_ray(rng, scene));
    const std::vector<Hit<T>> alone = via_packets<T>(scene, std::span<const Ray<T>>(filler, 8));
    for (int p = 0; p < 8; ++p) {
        Ray<T> rays[8];
        std::copy(filler, filler + 8, rays);
        rays[p] = ray;
        lanecast::HitPacket<T> h = garbage_hits<T>();
        ASSERT_EQ(scene.intersect(pack(rays), h), lanecast::Status::ok);
        for (int l = 0; l < 8; ++l) {
            const std::string where = "RayPacket, case in lane " + std::to_string(p) + ", lane " + std::to_string(l);
            if (l == p) expect_case(c, lane(h, l), t, where);
            else EXPECT_TRUE(h.id[l] == alone[std::size_t(l)].id && same_bits(h.t[l], alone[std::size_t(l)].t)) << where;
        }
    }
}

// The same with a CoherentPacket: the filler origins share the case's direction.
template <class T>
void check_coherent(const Scene& scene, const NamedCase<T>& c, const Ray<T>& ray, T t, Rng& rng) {
    Ray<T> filler[8];
    for (auto& r : filler) {
        const lanecast::Vec3 o = random_origin(rng, scene, {double(ray.dx), double(ray.dy), double(ray.dz)});
        r = {T(o.x), T(o.y), T(o.z), ray.dx, ray.dy, ray.dz};
    }
    lanecast::HitPacket<T> alone = garbage_hits<T>();
    ASSERT_EQ(scene.intersect(pack_coherent(filler, ray.dx, ray.dy, ray.dz), alone), lanecast::Status::ok);
    for (int p = 0; p < 8; ++p) {
        Ray<T> rays[8];
        std::copy(filler, filler + 8, rays);
        rays[p] = ray;
        lanecast::HitPacket<T> h = garbage_hits<T>();
        ASSERT_EQ(scene.intersect(pack_coherent(rays, ray.dx, ray.dy, ray.dz), h), lanecast::Status::ok);
        for (int l = 0; l < 8; ++l) {
            const std::string where = "CoherentPacket, case in lane " + std::to_string(p) + ", lane " + std::to_string(l);
            if (l == p) expect_case(c, lane(h, l), t, where);
            else EXPECT_TRUE(h.id[l] == alone.id[l] && same_bits(h.t[l], alone.t[l])) << where;
        }
    }
}

// The case ray at every position of a 17-ray stream.
template <class T>
void check_stream(const Scene& scene, const NamedCase<T>& c, const Ray<T>& ray, T t, Rng& rng) {
    std::vector<Ray<T>> filler;
    for (int i = 0; i < 17; ++i) filler.push_back(to_real<T>(random_ray(rng, scene)));
    const std::vector<Hit<T>> alone = via_stream<T>(scene, filler);
    for (std::size_t p = 0; p < filler.size(); ++p) {
        std::vector<Ray<T>> rays = filler;
        rays[p] = ray;
        const std::vector<Hit<T>> got = via_stream<T>(scene, rays);
        for (std::size_t i = 0; i < got.size(); ++i) {
            const std::string where = "stream, case at " + std::to_string(p) + ", ray " + std::to_string(i);
            if (i == p) expect_case(c, got[i], t, where);
            else EXPECT_TRUE(got[i].id == alone[i].id && same_bits(got[i].t, alone[i].t)) << where;
        }
    }
}

TYPED_TEST(SemanticsCases, ExactInEveryLaneAndEntryPoint) {
    using T = TypeParam;
    for_each_config([&](const Config& config) {
        for (const NamedCase<T>& c : named_cases<T>()) {
            SCOPED_TRACE(c.name + " (seed " + std::to_string(test_seed()) + ")");
            auto scene = builder_for(c.objects, config, c.epsilon).build();
            ASSERT_TRUE(scene.has_value()) << scene.error();
            Rng rng(test_seed());
            for (const T scale : {T(1), T(2), T(0.5)}) {
                if (scale != T(1) && !c.scalable) continue;
                SCOPED_TRACE("direction scaled by " + std::to_string(double(scale)));
                const Ray<T> ray = with_direction(c.ray, c.ray.dx * scale, c.ray.dy * scale, c.ray.dz * scale);
                const T t = c.id < 0 ? c.t : c.t / scale;
                check_packet(*scene, c, ray, t, rng);
                check_coherent(*scene, c, ray, t, rng);
                check_stream(*scene, c, ray, t, rng);
            }
        }
    });
}

}  // namespace
}  // namespace lctest
