// Every ISA gives bit-identical results to every other ISA (the kernels use no FMA:
// -ffp-contract=off, and sqrt and divide are correctly rounded), for all three entry points.
#include "packets.hpp"
#include "sweep.hpp"
#include "ulp.hpp"

namespace lctest {
namespace {

using lanecast::Hit;
using lanecast::Ray;
using lanecast::Scene;

constexpr int kRaysPerScene = 1024;

template <class T>
class EquivalenceIsa : public ::testing::Test {};
TYPED_TEST_SUITE(EquivalenceIsa, RealTypes, RealTypeNames);

/// Everything one ISA answers for a scene's rays: packets (with masks), coherent packets
/// (random shared direction and (0, 0, −1)) and the stream.
template <class T>
std::vector<Hit<T>> all_answers(const Scene& scene, const std::vector<Ray<T>>& rays, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<Hit<T>> out = via_stream<T>(scene, rays);
    for (std::size_t base = 0; base + 8 <= rays.size(); base += 8) {
        const lanecast::LaneMask mask = sweep_mask(rng, int(base / 8));
        lanecast::HitPacket<T> h = garbage_hits<T>();
        EXPECT_EQ(scene.intersect(pack(&rays[base]), h, mask), lanecast::Status::ok);
        for (int l = 0; l < 8; ++l) out.push_back(lane(h, l));
        const Ray<T>& r = rays[base];
        for (const bool ortho : {false, true}) {
            h = garbage_hits<T>();
            const auto p = ortho ? pack_coherent(&rays[base], T(0), T(0), T(-1)) : pack_coherent(&rays[base], r.dx, r.dy, r.dz);
            EXPECT_EQ(scene.intersect(p, h, mask), lanecast::Status::ok);
            for (int l = 0; l < 8; ++l) out.push_back(lane(h, l));
        }
    }
    return out;
}

TYPED_TEST(EquivalenceIsa, AllIsasBitIdentical) {
    using T = TypeParam;
    const std::vector<lanecast::Isa> isas = lanecast::supported_isas();
    if (isas.size() < 2) GTEST_SKIP() << "this CPU runs only one ISA";
    for (const lanecast::Quadratic q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook}) {
        SCOPED_TRACE(std::string("quadratic=") + name(q));
        for (const SweepScene& s : sweep_scenes(test_seed())) {
            SCOPED_TRACE(s.trace());
            std::vector<Ray<T>> rays;
            std::vector<Hit<T>> first;
            for (const lanecast::Isa isa : isas) {
                auto scene = builder_for(s.objects, {isa, q}).build();
                ASSERT_TRUE(scene.has_value()) << scene.error();
                ASSERT_EQ(scene->isa(), isa);
                if (rays.empty()) {
                    Rng rng(s.seed);
                    for (int i = 0; i < kRaysPerScene; ++i) rays.push_back(to_real<T>(random_ray(rng, *scene)));
                }
                const std::vector<Hit<T>> got = all_answers<T>(*scene, rays, s.seed);
                if (first.empty()) {
                    first = got;
                    continue;
                }
                ASSERT_EQ(got.size(), first.size());
                int bad = 0;
                for (std::size_t i = 0; i < got.size(); ++i)
                    if (got[i].id != first[i].id || !same_bits(got[i].t, first[i].t))
                        if (++bad <= 5)
                            ADD_FAILURE() << lanecast::to_string(isa) << " vs " << lanecast::to_string(isas[0])
                                          << " answer " << i << ": id " << got[i].id << " t " << got[i].t << " vs id "
                                          << first[i].id << " t " << first[i].t;
                EXPECT_EQ(bad, 0);
            }
        }
    }
}

}  // namespace
}  // namespace lctest
