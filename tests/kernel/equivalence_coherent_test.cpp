// CoherentPacket::intersect (one direction shared by 8 rays) against the scalar reference in
// the same precision and formulation: random shared directions, and exactly (0, 0, −1), the
// orthographic fast path, where the stable formulation computes t = fz ∓ √Δ instead of c/q, q/a.
#include "equivalence_bounds.hpp"
#include "packets.hpp"
#include "sweep.hpp"
#include "tally.hpp"


namespace lctest {
namespace {

using lanecast::Ray;
using lanecast::Scene;
using lanecast::Vec3;

constexpr int kCoherentPackets = 300;  // 36,000 rays per direction kind, ~20k active

// Bounds outside the ambiguity band, per direction kind and formulation (default seed,
// ≈20k active lanes per precision × ISA; in brackets the worst over seeds 1..30):
// - random shared direction: the general bounds of equivalence_bounds.hpp.
// - (0, 0, −1), stable: the orthographic t = fz ∓ √Δ is accurate to the scale of its operands,
//   not of t, so it is measured in ulp(|o − c| + r) of the winning sphere: max 2 [5.5].
// - (0, 0, −1), textbook: d·d = 1 makes 1/(d·d) exact, so t equals the reference bit for bit.
// The direction is fixed, so one sweep scene can put a whole band of its rays in the ambiguity
// band (6.7–6.9 % excluded on LANECAST_TEST_SEED=1252793028, every ISA alike, no mismatch):
// up to 10 % may be excluded here.
constexpr Bounds kOrthoStable{lanecast::bounds::kOrthoStable.max, lanecast::bounds::kOrthoStable.p999, 0.1};
constexpr Bounds kOrthoTextbook{lanecast::bounds::kOrthoTextbook.max, lanecast::bounds::kOrthoTextbook.p999, 0.1};

template <class T>
class EquivalenceCoherent : public ::testing::Test {};
TYPED_TEST_SUITE(EquivalenceCoherent, RealTypes, RealTypeNames);

// Casts packets of shared direction (dir(rng) per packet) and checks every lane.
template <class T, class DirFn>
Tally sweep_coherent(const Config& c, Metric metric, DirFn&& dir) {
    Tally tally;
    for_each_sweep_scene(c, [&](const Scene& scene, Rng& rng) {
        const Oracle<T> oracle(scene, c.quadratic);
        for (int k = 0; k < kCoherentPackets; ++k) {
            const Vec3 d = dir(rng);
            const T dx = T(d.x), dy = T(d.y), dz = T(d.z);
            Ray<T> rays[8];
            for (auto& r : rays) {
                const Vec3 o = random_origin(rng, scene, d);
                r = {T(o.x), T(o.y), T(o.z), dx, dy, dz};
            }
            const lanecast::LaneMask mask = sweep_mask(rng, k);
            lanecast::HitPacket<T> h = garbage_hits<T>();
            EXPECT_EQ(scene.intersect(pack_coherent(rays, dx, dy, dz), h, mask), lanecast::Status::ok);
            for (int l = 0; l < 8; ++l) {
                const std::string where = "packet " + std::to_string(k) + " mask " + std::to_string(mask) +
                                          " lane " + std::to_string(l);
                if ((mask >> l) & 1u)
                    check_same_precision(tally, oracle, rays[l], lane(h, l), metric, where);
                else
                    check_inactive(h.t[l], h.id[l], where);
            }
        }
    });
    return tally;
}

TYPED_TEST(EquivalenceCoherent, RandomSharedDirectionMatchesReference) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        const Tally tally = sweep_coherent<T>(c, Metric::ulp, [](Rng& rng) {
            const Vec3 u = rng.unit_vector();
            const double len = rng.log_uniform(0.1, 10);
            return Vec3{u.x * len, u.y * len, u.z * len};
        });
        expect_within(tally, general_bounds<T>(c.quadratic),
                      std::string("equivalence coherent random-dir ") + precision_name<T>() + " " + describe(c));
    });
}

TYPED_TEST(EquivalenceCoherent, OrthographicDirectionMatchesReference) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        const bool stable = c.quadratic == lanecast::Quadratic::stable;
        const Tally tally = sweep_coherent<T>(c, stable ? Metric::scaled : Metric::ulp,
                                              [](Rng&) { return Vec3{0, 0, -1}; });
        expect_within(tally, stable ? kOrthoStable : kOrthoTextbook,
                      std::string("equivalence coherent ortho ") + precision_name<T>() + " " + describe(c));
    });
}

}  // namespace
}  // namespace lctest
