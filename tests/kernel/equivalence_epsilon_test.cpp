// The acceptance epsilon is the scene's, not a constant (docs/design.md §5): the sweep's scenes built
// with epsilon 0 and 0.5 (a large one that rejects many near roots, so origins inside or just
// outside a sphere see its far side or the next object) against the scalar reference with the
// same epsilon, on RayPacket (sweep masks) and the stream, with the general bounds.
#include "equivalence_bounds.hpp"
#include "packets.hpp"
#include "sweep.hpp"

namespace lctest {
namespace {

using lanecast::Ray;

template <class T>
class EquivalenceEpsilon : public ::testing::Test {};
TYPED_TEST_SUITE(EquivalenceEpsilon, RealTypes, RealTypeNames);

constexpr int kEpsilonPackets = 150;

TYPED_TEST(EquivalenceEpsilon, NonDefaultEpsilonMatchesReference) {
    using T = TypeParam;
    for (const double epsilon : {0.0, 0.5}) {
        SCOPED_TRACE("epsilon " + std::to_string(epsilon));
        for_each_config([&](const Config& c) {
            Tally tally;
            for (const SweepScene& s : sweep_scenes(test_seed())) {
                SCOPED_TRACE(s.trace());
                auto scene = builder_for(s.objects, c, epsilon).build();
                ASSERT_TRUE(scene.has_value()) << scene.error();
                ASSERT_EQ(scene->epsilon(), epsilon);
                const Oracle<T> oracle(*scene, c.quadratic);
                Rng rng(s.seed);
                for (int k = 0; k < kEpsilonPackets; ++k) {
                    Ray<T> rays[8];
                    for (auto& r : rays) r = to_real<T>(random_ray(rng, *scene));
                    const lanecast::LaneMask mask = sweep_mask(rng, k);
                    lanecast::HitPacket<T> h = garbage_hits<T>();
                    ASSERT_EQ(scene->intersect(pack(rays), h, mask), lanecast::Status::ok);
                    const auto stream = via_stream<T>(*scene, std::span<const Ray<T>>(rays, 8));
                    for (int l = 0; l < 8; ++l) {
                        const std::string where = "packet " + std::to_string(k) + " lane " + std::to_string(l);
                        if ((mask >> l) & 1u) check_same_precision(tally, oracle, rays[l], lane(h, l), Metric::ulp, where);
                        else check_inactive(h.t[l], h.id[l], where);
                        check_same_precision(tally, oracle, rays[l], stream[std::size_t(l)], Metric::ulp, "stream " + where);
                    }
                }
            }
            expect_within(tally, general_bounds<T>(c.quadratic),
                          "equivalence epsilon=" + std::to_string(epsilon) + " " + precision_name<T>() + " " + describe(c));
        });
    }
}

}  // namespace
}  // namespace lctest
