// The renderer against an independent oracle (docs/design.md §7, §10): every pixel of every render
// of the sweep, binned and unbinned, against scalar_ref in the same precision and formulation
// (stable: ids identical outside the ambiguity band, t within the conditioned orthographic
// bound of tests/bounds/accuracy_bounds.hpp; textbook: d·d = 1 makes the kernel's hoisted 1/(2a) exact,
// so every pixel, band included, has the reference's id and t bit for bit) — so textbook
// renders, which share the coherent kernel with CoherentPacket::intersect, are checked against
// code that is not the kernel's.
#include "equivalence_bounds.hpp"
#include "render_support.hpp"
#include "tally.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lctest {
namespace {

using lanecast::Frame;

template <class T>
class RenderOracle : public ::testing::Test {};
TYPED_TEST_SUITE(RenderOracle, RealTypes, RealTypeNames);

// The reference's answer for every pixel of one scene (it depends on neither ISA nor binning).
template <class T>
struct PixelRefs {
    std::vector<lanecast::Ray<T>> rays;
    std::vector<lanecast::Hit<T>> want;
    std::vector<bool> ambiguous;
    std::vector<T> scale;  ///< |o − c| + r of the reference's sphere (0: a plane or a miss)
    std::vector<double> kappa;  ///< condition factor of t at the pixel (ortho_kappa)
};

// The ortho solve t = fz ∓ √Δ, Δ = r² − Δx² − Δy², and the reference's general stable solve
// both round Δ to ~u·r², which moves √Δ by (r/√Δ)·u·r/2: towards the rim two correct solves
// differ by ~kappa ulps of |o − c| + r, kappa = 1 + ρ/√(r² − ρ²) (the condition factor of
// numerics/root_geometry.hpp), up to ~100 at the band's edge (|Δ|/r² = 1e-4). Seed 25 drew a
// pixel at ρ²/r² = 0.9988 (kappa 30) that differed by 9.1 ulps, past the raw bound of 8
// (conditioned: 0.3). So renders measure the conditioned error, ulps / kappa.
double ortho_kappa(const scalar_ref::World<double>& w, int id, double x, double y) {
    const auto* s = dynamic_cast<const scalar_ref::Sphere<double>*>(w.objects[std::size_t(id)].get());
    if (s == nullptr) return 1;
    const double dx = x - s->get_center().x, dy = y - s->get_center().y, r = s->get_radius();
    const double rho = std::sqrt(dx * dx + dy * dy), half_chord = std::sqrt(std::max(0.0, (r - rho) * (r + rho)));
    return half_chord > 0 ? 1 + rho / half_chord : std::numeric_limits<double>::infinity();
}

template <class T>
PixelRefs<T> pixel_refs(const lanecast::Scene& scene, const lanecast::ViewPlane& vp, lanecast::Quadratic q) {
    const Oracle<T> oracle(scene, q);
    PixelRefs<T> p;
    for (int r = 0; r < vp.vres; ++r)
        for (int col = 0; col < vp.hres; ++col) {
            const lanecast::Ray<T> ray = pixel_ray<T>(vp, r, col);
            p.rays.push_back(ray);
            p.want.push_back(oracle.same_precision(ray));
            p.ambiguous.push_back(oracle.ambiguous(ray));
            p.scale.push_back(p.want.back().id >= 0 ? ortho_scale(oracle.wide(), p.want.back().id, ray) : T(0));
            p.kappa.push_back(p.want.back().id >= 0 ? ortho_kappa(oracle.wide(), p.want.back().id, ray.ox, ray.oy) : 1);
        }
    return p;
}

TYPED_TEST(RenderOracle, EveryPixelMatchesScalarRef) {
    using T = TypeParam;
    const std::vector<Config> configs = all_configs();
    for (const auto q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook}) {
        const bool stable = q == lanecast::Quadratic::stable;
        std::vector<Tally> tallies(2 * configs.size());  // [binning][config]
        long textbook_differences = 0;
        for (const RenderScene& rs : render_sweep(test_seed())) {
            SCOPED_TRACE(rs.name + " seed " + std::to_string(test_seed()));
            PixelRefs<T> refs;
            for (const bool binning : {true, false})
                for (std::size_t k = 0; k < configs.size(); ++k) {
                    const Config c = configs[k];
                    if (c.quadratic != q) continue;
                    SCOPED_TRACE(describe(c));
                    auto scene = builder_for(rs.objects, c, rs.epsilon).build();
                    ASSERT_TRUE(scene.has_value()) << scene.error();
                    if (refs.rays.empty()) refs = pixel_refs<T>(*scene, rs.vp, q);
                    lanecast::RenderOptions opt;
                    opt.precision = sizeof(T) == sizeof(float) ? lanecast::Precision::f32 : lanecast::Precision::f64;
                    opt.binning = binning;
                    const Frame f = render_or_fail(*scene, rs.vp, opt);
                    ASSERT_EQ(f.id.size(), refs.rays.size());
                    for (std::size_t i = 0; i < f.id.size(); ++i) {
                        const lanecast::Hit<T> got{T(f.t[i]), f.id[i]}, want = refs.want[i];
                        const std::string where = rs.name + " pixel " + std::to_string(i / std::size_t(rs.vp.hres)) +
                                                  "," + std::to_string(i % std::size_t(rs.vp.hres));
                        if (!stable && (got.id != want.id || !same_bits(got.t, want.t)) && ++textbook_differences <= 5)
                            ADD_FAILURE() << where << ": id " << got.id << " t " << got.t << ", reference id "
                                          << want.id << " t " << want.t;
                        double error = 0;
                        if (got.id >= 0 && got.id == want.id)
                            error = stable && refs.scale[i] > T(0)
                                        ? scaled_ulps(got.t, want.t, refs.scale[i]) / refs.kappa[i]
                                        : double(ulp_distance(got.t, want.t));
                        record(tallies[(binning ? 0 : configs.size()) + k], refs.ambiguous[i], refs.rays[i], got,
                               want, error, where);
                    }
                }
        }
        EXPECT_EQ(textbook_differences, 0) << "textbook render vs scalar_ref, bit for bit";
        for (const bool binning : {true, false}) {
            const lanecast::bounds::ErrorBound& b =
                stable ? lanecast::bounds::kOrthoRenderConditioned : lanecast::bounds::kOrthoTextbook;
            // The band excludes more than in the packet sweeps: render scenes have spheres
            // straddling the view plane and, in the s = 1e4 scene, far small spheres whose every
            // pixel lies in textbook's band aΔ/(f·d)² < 1e-4 (measured 27%; textbook is compared
            // bit for bit everywhere above, band included); stable excludes 0.3%.
            for (std::size_t k = 0; k < configs.size(); ++k)
                if (configs[k].quadratic == q)
                    expect_within(tallies[(binning ? 0 : configs.size()) + k], Bounds{b.max, b.p999, stable ? 0.02 : 0.3},
                                  std::string("render vs scalar_ref ") + (binning ? "binned " : "unbinned ") +
                                      precision_name<T>() + " " + describe(configs[k]));
        }
    }
}

}  // namespace
}  // namespace lctest
