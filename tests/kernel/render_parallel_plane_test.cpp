// Planes parallel to the orthographic view direction d = (0, 0, −1) in renders (docs/design.md
// §5, §10): d·n = ±0, so no pixel ray hits such a plane — not the rays beside it (±inf) and not
// the rays lying in it (0/0) — and it hides nothing behind it. Every pixel has an exact
// expectation, met by the render (binned and unbinned, every ISA, both formulations, float and
// double) and by scalar_ref.
#include "render_support.hpp"
#include "tally.hpp"

namespace lctest {
namespace {

using lanecast::Frame;
using lanecast::Scene;

template <class T>
class RenderParallelPlane : public ::testing::Test {};
TYPED_TEST_SUITE(RenderParallelPlane, RealTypes, RealTypeNames);

struct ParallelCase {
    const char* name;
    lanecast::Vec3 point, normal;
};

// 16×8 pixels of size 1: centres x = col − 7.5, y = row − 3.5, exact in float.
constexpr int kCols = 16, kRows = 8;
// The sphere behind every plane: centre (−0.25, 0.25, −20), r = 3. Pixel offsets from its
// axis are k ± 1/4, so 16ρ² ≡ 2 (mod 4) never equals 16r² = 144: no pixel is near tangent.
constexpr double kCx = -0.25, kCy = 0.25, kR = 3;

TYPED_TEST(RenderParallelPlane, NeverHitNotEvenInThePlane) {
    using T = TypeParam;
    lanecast::ViewPlane vp;
    vp.hres = kCols, vp.vres = kRows;
    const ParallelCase cases[] = {
        {"x = 0.5: column 8's rays lie in it", {0.5, 0, 0}, {1, 0, 0}},
        {"x = 0.5, normal -x", {0.5, 7, -3}, {-1, 0, 0}},
        {"x = 0.5, normal (1, 0, -0)", {0.5, 0, 0}, {1, 0, -0.0}},
        {"x = 0: between columns", {0, 0, 0}, {1, 0, 0}},
        {"y = -1.5: row 2's rays lie in it", {0, -1.5, 0}, {0, 1, 0}},
        {"x = y: the diagonal's rays lie in it", {0.5, 0.5, 0}, {1, -1, 0}},
        {"normal (3, 4, 0): pixel (0.5, 0.5) lies in it", {0.5, 0.5, 0}, {3, 4, 0}},
    };
    for (const ParallelCase& c : cases) {
        SCOPED_TRACE(c.name);
        const std::vector<ObjectDesc> objects = {plane(c.point, c.normal), sphere({kCx, kCy, -20}, kR)};
        for_each_render<T>(objects, vp, [&](const Frame& f, const Scene& scene, const Config& config) {
            const Oracle<T> oracle(scene, config.quadratic);
            for (int r = 0; r < kRows; ++r)
                for (int col = 0; col < kCols; ++col) {
                    const std::size_t i = std::size_t(r * kCols + col);
                    const std::string where = "pixel " + std::to_string(r) + "," + std::to_string(col);
                    const double dx = col - 7.5 - kCx, dy = r - 3.5 - kCy;
                    const int want_id = dx * dx + dy * dy < kR * kR ? 1 : -1;
                    const lanecast::Ray<T> ray = pixel_ray<T>(vp, r, col);
                    const lanecast::Hit<T> ref = oracle.same_precision(ray);
                    EXPECT_EQ(f.id[i], want_id) << where;
                    EXPECT_EQ(ref.id, want_id) << where << " (scalar_ref)";
                    if (want_id < 0) {
                        EXPECT_EQ(f.t[i], std::numeric_limits<double>::infinity()) << where;
                        continue;
                    }
                    // The sphere's t as the ortho path computes it: textbook bit for bit,
                    // stable within the orthographic bound (tests/bounds/accuracy_bounds.hpp).
                    const T got = T(f.t[i]);
                    if (config.quadratic == lanecast::Quadratic::textbook)
                        EXPECT_TRUE(same_bits(got, ref.t)) << where << ": " << got << " vs " << ref.t;
                    else
                        EXPECT_LE(scaled_ulps(got, ref.t, ortho_scale(oracle.wide(), 1, ray)),
                                  lanecast::bounds::kOrthoStable.max)
                            << where << ": " << got << " vs " << ref.t;
                }
        });
    }
}

}  // namespace
}  // namespace lctest
