// The renderer against an independent oracle (DESIGN.md §7, §10): every pixel of every render
// of the sweep, binned and unbinned, against scalar_ref in the same precision and formulation
// (ids identical outside the ambiguity band, t within the orthographic bounds of
// tests/bounds/accuracy_bounds.hpp) — so textbook renders, which share the coherent kernel with
// CoherentPacket::intersect, are checked against code that is not the kernel's.
#include "equivalence_bounds.hpp"
#include "render_support.hpp"
#include "tally.hpp"

namespace lctest {
namespace {

using lanecast::Frame;

template <class T>
class RenderOracle : public ::testing::Test {};
TYPED_TEST_SUITE(RenderOracle, RealTypes, RealTypeNames);

// Pixel (r, c)'s ray as the renderer forms it in T (eq. 3.10).
template <class T>
lanecast::Ray<T> pixel_ray(const lanecast::ViewPlane& vp, int r, int c) {
    const T s = T(vp.pixel_size);
    return {s * T((c + 0.5) - 0.5 * vp.hres), s * T((r + 0.5) - 0.5 * vp.vres), T(vp.zw), T(0), T(0), T(-1)};
}

TYPED_TEST(RenderOracle, EveryPixelMatchesScalarRef) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        const bool stable = c.quadratic == lanecast::Quadratic::stable;
        for (const bool binning : {true, false}) {
            Tally tally;
            for (const RenderScene& rs : render_sweep(test_seed())) {
                SCOPED_TRACE(rs.name + " seed " + std::to_string(test_seed()));
                auto scene = builder_for(rs.objects, c, rs.epsilon).build();
                ASSERT_TRUE(scene.has_value()) << scene.error();
                const Oracle<T> oracle(*scene, c.quadratic);
                lanecast::RenderOptions opt;
                opt.precision = sizeof(T) == sizeof(float) ? lanecast::Precision::f32 : lanecast::Precision::f64;
                opt.binning = binning;
                const Frame f = render_or_fail(*scene, rs.vp, opt);
                ASSERT_EQ(f.id.size(), std::size_t(rs.vp.hres) * std::size_t(rs.vp.vres));
                for (int r = 0; r < rs.vp.vres; ++r)
                    for (int col = 0; col < rs.vp.hres; ++col) {
                        const std::size_t i = std::size_t(r) * std::size_t(rs.vp.hres) + std::size_t(col);
                        const lanecast::Hit<T> got{T(f.t[i]), f.id[i]};
                        check_same_precision(tally, oracle, pixel_ray<T>(rs.vp, r, col), got,
                                             stable ? Metric::scaled : Metric::ulp,
                                             rs.name + " pixel " + std::to_string(r) + "," + std::to_string(col));
                    }
            }
            const lanecast::bounds::ErrorBound& b = stable ? lanecast::bounds::kOrthoStable : lanecast::bounds::kOrthoTextbook;
            // The band may exclude more here than in the packet sweeps: render scenes have
            // spheres straddling the view plane (origins near a surface) and tiny spheres.
            expect_within(tally, Bounds{b.max, b.p999, 0.05},
                          std::string("render vs scalar_ref ") + (binning ? "binned " : "unbinned ") +
                              precision_name<T>() + " " + describe(c));
        }
    });
}

}  // namespace
}  // namespace lctest
