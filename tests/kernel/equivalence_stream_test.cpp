// The stream entry point (std::span of Ray/Hit) against the scalar reference, and against the
// packet entry point bit for bit (same ISA): streams of 0, 1, 7, 8, 9, 17 and 100 rays.
#include "equivalence_bounds.hpp"
#include "packets.hpp"
#include "sweep.hpp"
#include "tally.hpp"

#include <array>

namespace lctest {
namespace {

using lanecast::Hit;
using lanecast::Ray;
using lanecast::Scene;

constexpr std::array<int, 7> kLengths{0, 1, 7, 8, 9, 17, 100};
constexpr int kRoundsPerScene = 10;  // 10 × 142 rays × 15 scenes = 21,300 rays

template <class T>
class EquivalenceStream : public ::testing::Test {};
TYPED_TEST_SUITE(EquivalenceStream, RealTypes, RealTypeNames);

TYPED_TEST(EquivalenceStream, MatchesReferenceAndPackets) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        Tally tally;
        long differ_from_packets = 0;
        for_each_sweep_scene(c, [&](const Scene& scene, Rng& rng) {
            const Oracle<T> oracle(scene, c.quadratic);
            for (int round = 0; round < kRoundsPerScene; ++round) {
                for (int n : kLengths) {
                    std::vector<Ray<T>> rays{std::size_t(n), Ray<T>{}};
                    for (auto& r : rays) r = to_real<T>(random_ray(rng, scene));
                    const std::vector<Hit<T>> got = via_stream<T>(scene, rays);
                    const std::vector<Hit<T>> packets = via_packets<T>(scene, rays);
                    for (std::size_t i = 0; i < rays.size(); ++i) {
                        const std::string where = "stream of " + std::to_string(n) + " ray " + std::to_string(i);
                        check_same_precision(tally, oracle, rays[i], got[i], Metric::ulp, where);
                        if (got[i].id != packets[i].id || !same_bits(got[i].t, packets[i].t)) {
                            if (++differ_from_packets <= 5)
                                ADD_FAILURE() << where << ": stream gives id " << got[i].id << " t " << got[i].t
                                              << ", packet gives id " << packets[i].id << " t " << packets[i].t
                                              << " for " << show(rays[i]);
                        }
                    }
                }
            }
        });
        EXPECT_EQ(differ_from_packets, 0);
        expect_within(tally, general_bounds<T>(c.quadratic),
                      std::string("equivalence stream ") + precision_name<T>() + " " + describe(c));
    });
}

TYPED_TEST(EquivalenceStream, EmptyStreamIsOk) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        auto scene = builder_for({sphere({0, 0, 0}, 1)}, c).build();
        ASSERT_TRUE(scene.has_value()) << scene.error();
        EXPECT_EQ(scene->intersect(std::span<const Ray<T>>(), std::span<Hit<T>>()), lanecast::Status::ok);
    });
}

}  // namespace
}  // namespace lctest
