// RayPacket::intersect against the scalar reference in the same precision and formulation
// (docs/design.md §7), over the randomized sweep of object counts, mixes and lane masks.
#include "equivalence_bounds.hpp"
#include "packets.hpp"
#include "sweep.hpp"
#include "tally.hpp"


namespace lctest {
namespace {

using lanecast::Hit;
using lanecast::Ray;
using lanecast::Scene;

constexpr int kPacketsPerScene = 300;  // 15 scenes × 2400 rays = 36,000 rays, ~20k active

template <class T>
class EquivalencePacket : public ::testing::Test {};
TYPED_TEST_SUITE(EquivalencePacket, RealTypes, RealTypeNames);

TYPED_TEST(EquivalencePacket, SamePrecisionMatchesReference) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        Tally tally;
        for_each_sweep_scene(c, [&](const Scene& scene, Rng& rng) {
            const Oracle<T> oracle(scene, c.quadratic);
            for (int k = 0; k < kPacketsPerScene; ++k) {
                Ray<T> rays[8];
                for (auto& r : rays) r = to_real<T>(random_ray(rng, scene));
                const lanecast::LaneMask mask = sweep_mask(rng, k);
                lanecast::HitPacket<T> h = garbage_hits<T>();
                ASSERT_EQ(scene.intersect(pack(rays), h, mask), lanecast::Status::ok);
                for (int l = 0; l < 8; ++l) {
                    const std::string where = "packet " + std::to_string(k) + " mask " + std::to_string(mask) +
                                              " lane " + std::to_string(l);
                    if ((mask >> l) & 1u)
                        check_same_precision(tally, oracle, rays[l], lane(h, l), Metric::ulp, where);
                    else
                        check_inactive(h.t[l], h.id[l], where);
                }
            }
        });
        expect_within(tally, general_bounds<T>(c.quadratic),
                      std::string("equivalence packet ") + precision_name<T>() + " " + describe(c));
    });
}

}  // namespace
}  // namespace lctest
