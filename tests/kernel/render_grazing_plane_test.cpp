// Planes at grazing angles to the orthographic view direction in renders (docs/design.md §5,
// §10): t = (a − o)·n / (d·n) with d·n tiny. A normal (1, 0, 2^-40) stays exact through the
// builder's normalization and the rounding to float, so every pixel's t has a closed form; at
// random grazing angles every plane pixel equals scalar_ref's bit for bit (both evaluate the
// same point–normal form in the same order). Binned and unbinned, every ISA, both
// formulations, float and double.
#include "render_support.hpp"
#include "tally.hpp"

#include <cmath>
#include <numbers>

namespace lctest {
namespace {

using lanecast::Frame;
using lanecast::Scene;

template <class T>
class RenderGrazingPlane : public ::testing::Test {};
TYPED_TEST_SUITE(RenderGrazingPlane, RealTypes, RealTypeNames);

constexpr double k2p40 = 0x1p40;

// A plane through a = (x0, y0, −50) (zw − a.z = 150) with normal (sx, sy, 2^-40), one of sx, sy
// ±1 and the other 0. Pixel ray o = (x, y, 100): (a − o)·n = −g + (−150)·2^-40 with
// g = sx(x − x0) + sy(y − y0) a whole number, d·n = −2^-40, so t = g·2^40 + 150: exact in double
// (43 bits); in float the 150·2^-40 is below half an ulp of g unless g = 0, so t = g·2^40 for
// g ≠ 0 and 150 for g = 0. g < 0: t < 0, a miss.
struct GrazingCase {
    const char* name;
    double x0, y0, sx, sy;
};

template <class T>
double closed_form_t(const GrazingCase& c, double x, double y) {
    const double g = c.sx * (x - c.x0) + c.sy * (y - c.y0);
    if (g < 0) return std::numeric_limits<double>::infinity();
    return g * k2p40 + (g == 0 || sizeof(T) == sizeof(double) ? 150 : 0);
}

// Two spheres in front of the plane (id 0 left, id 2 right; centres ±4.25, 0.25, r = 2:
// offsets k ± 1/4 keep every pixel clear of their rims) — the plane's huge t loses to them.
TYPED_TEST(RenderGrazingPlane, ClosedFormT) {
    using T = TypeParam;
    lanecast::ViewPlane vp;
    vp.hres = 16, vp.vres = 8;
    const GrazingCase cases[] = {{"x >= 0.5 sees it", 0.5, 3, 1, 0}, {"y <= -0.5 sees it", 3, -0.5, 0, -1}};
    for (const GrazingCase& c : cases) {
        SCOPED_TRACE(c.name);
        const std::vector<ObjectDesc> objects = {sphere({-4.25, 0.25, 0}, 2),
                                                 plane({c.x0, c.y0, -50}, {c.sx, c.sy, 0x1p-40}),
                                                 sphere({4.25, 0.25, 0}, 2)};
        for_each_render<T>(objects, vp, [&](const Frame& f, const Scene& scene, const Config& config) {
            const Oracle<T> oracle(scene, config.quadratic);
            for (int r = 0; r < vp.vres; ++r)
                for (int col = 0; col < vp.hres; ++col) {
                    const std::size_t i = std::size_t(r * vp.hres + col);
                    const std::string where = "pixel " + std::to_string(r) + "," + std::to_string(col);
                    const double x = col - 7.5, y = r - 3.5;
                    const lanecast::Hit<T> ref = oracle.same_precision(pixel_ray<T>(vp, r, col));
                    const bool left = (x + 4.25) * (x + 4.25) + (y - 0.25) * (y - 0.25) < 4;
                    const bool right = (x - 4.25) * (x - 4.25) + (y - 0.25) * (y - 0.25) < 4;
                    if (left || right) {
                        EXPECT_EQ(f.id[i], left ? 0 : 2) << where;
                        EXPECT_EQ(ref.id, f.id[i]) << where << " (scalar_ref)";
                        continue;
                    }
                    const double want = closed_form_t<T>(c, x, y);
                    EXPECT_EQ(f.id[i], std::isinf(want) ? -1 : 1) << where;
                    EXPECT_EQ(f.t[i], want) << where;
                    EXPECT_EQ(ref.id, f.id[i]) << where << " (scalar_ref)";
                    EXPECT_EQ(double(ref.t), want) << where << " (scalar_ref)";
                }
        });
    }
}

// Three planes at 1e-7..1e-2 rad from the view direction, random orientation about it, through
// random points below the view plane; 37×23 pixels of random size. Every pixel: the reference's
// id and t bits (no ambiguity band: both sides compute each plane's t identically, so even
// near-ties resolve alike).
TYPED_TEST(RenderGrazingPlane, MatchesScalarRefBitForBit) {
    using T = TypeParam;
    Rng rng(test_seed());
    for (int scene_k = 0; scene_k < 6; ++scene_k) {
        lanecast::ViewPlane vp;
        vp.hres = 37, vp.vres = 23, vp.pixel_size = rng.log_uniform(1e-2, 1e2);
        std::vector<ObjectDesc> objects;
        for (int p = 0; p < 3; ++p) {
            const double theta = rng.log_uniform(1e-7, 1e-2), phi = rng.uniform(0, 2 * std::numbers::pi);
            const double sign = rng.unit() < 0.5 ? -1 : 1, w = 20 * vp.pixel_size;
            objects.push_back(plane({rng.uniform(-w, w), rng.uniform(-w, w), vp.zw - rng.uniform(1, 300)},
                                    {std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi),
                                     sign * std::sin(theta)}));
        }
        SCOPED_TRACE("scene " + std::to_string(scene_k) + " seed " + std::to_string(test_seed()));
        for_each_render<T>(objects, vp, [&](const Frame& f, const Scene& scene, const Config& config) {
            const Oracle<T> oracle(scene, config.quadratic);
            long hits = 0, differences = 0;
            for (int r = 0; r < vp.vres; ++r)
                for (int col = 0; col < vp.hres; ++col) {
                    const std::size_t i = std::size_t(r * vp.hres + col);
                    const lanecast::Hit<T> ref = oracle.same_precision(pixel_ray<T>(vp, r, col));
                    hits += ref.id >= 0;
                    if (f.id[i] == ref.id && same_bits(T(f.t[i]), ref.t)) continue;
                    if (++differences <= 5)
                        ADD_FAILURE() << "pixel " << r << "," << col << ": id " << f.id[i] << " t " << f.t[i]
                                      << ", scalar_ref id " << ref.id << " t " << ref.t;
                }
            EXPECT_EQ(differences, 0);
            EXPECT_GT(hits, 0) << "each plane is seen from one side: some pixels must hit";
        });
    }
}

}  // namespace
}  // namespace lctest
