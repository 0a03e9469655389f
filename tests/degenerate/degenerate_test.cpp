// Degenerate scenes (issue: hostile input): zero objects, a million objects, all objects
// identical, objects far outside the view. Expected: correct answers, no crash, and the
// renderer's binned path equal to a brute-force cast of the same pixel rays.
#include <lanecast/lanecast.hpp>
#include <lanecast/scenefile/random_scene.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using namespace lanecast;

// The frame's pixel rays cast through the stream entry point (every object, id order).
template <class T>
std::vector<Hit<T>> cast_pixels(const Scene& scene, const ViewPlane& vp) {
    std::vector<Ray<T>> rays;
    for (int r = 0; r < vp.vres; ++r)
        for (int c = 0; c < vp.hres; ++c)
            rays.push_back({T(vp.pixel_size) * T(c - 0.5 * vp.hres + 0.5), T(vp.pixel_size) * T(r - 0.5 * vp.vres + 0.5),
                            T(vp.zw), 0, 0, -1});
    std::vector<Hit<T>> hits(rays.size());
    EXPECT_EQ(scene.intersect(std::span<const Ray<T>>(rays), std::span<Hit<T>>(hits)), Status::ok);
    return hits;
}

// Renders with binning and checks ids against the brute-force cast; returns the hit count.
// Binned renders use the orthographic solve (t = fz − √Δ), the stream the general one (c/q):
// ids must agree exactly here (no ties, no tangents), t to a few ulp.
template <class T>
std::size_t expect_render_matches_cast(const Scene& scene, const ViewPlane& vp) {
    RenderOptions opt;
    opt.precision = sizeof(T) == 4 ? Precision::f32 : Precision::f64;
    const auto frame = render(scene, vp, opt);
    EXPECT_TRUE(frame.has_value());
    if (!frame) return 0;
    const auto hits = cast_pixels<T>(scene, vp);
    std::size_t hit_count = 0, mismatches = 0;
    for (std::size_t i = 0; i < hits.size(); ++i) {
        hit_count += hits[i].id >= 0;
        if (frame->id[i] != hits[i].id) {
            if (++mismatches < 5) ADD_FAILURE() << "pixel " << i << ": render id " << frame->id[i] << ", cast id " << hits[i].id;
        } else if (hits[i].id >= 0) {
            EXPECT_NEAR(frame->t[i], double(hits[i].t), 1e-4 * double(hits[i].t)) << "pixel " << i;
        }
    }
    EXPECT_EQ(mismatches, 0u);
    return hit_count;
}

TEST(Degenerate, ZeroObjects) {
    const auto scene = SceneBuilder().background({0.25f, 0.5f, 1}).build();
    ASSERT_TRUE(scene) << scene.error();
    EXPECT_NE(scene->describe().find("kernel=empty"), std::string::npos) << scene->describe();
    ViewPlane vp{17, 9, 1.0, 1.0, 100.0};
    for (const Precision p : {Precision::f32, Precision::f64}) {
        RenderOptions opt;
        opt.precision = p;
        const auto frame = render(*scene, vp, opt);
        ASSERT_TRUE(frame);
        for (std::size_t i = 0; i < frame->id.size(); ++i) {
            EXPECT_EQ(frame->id[i], -1);
            EXPECT_EQ(frame->rgb[i], (Color{0.25f, 0.5f, 1}));
        }
        const Image8 img = display(*frame, vp.gamma);
        EXPECT_EQ(img.rgb[0], 63);  // (int)(255 * 0.25)
        EXPECT_EQ(img.rgb[2], 255);
    }
    EXPECT_EQ(expect_render_matches_cast<float>(*scene, vp), 0u);
}

TEST(Degenerate, OneMillionSpheres) {
    SceneBuilder b;
    lanecast::scenefile::SplitMix64 rng{7};
    for (int i = 0; i < 1'000'000; ++i)
        b.add(SphereDesc{{rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-200, 50)}, rng.uniform(0.05, 0.2),
                         {1, 1, 1}});
    const auto scene = b.build();
    ASSERT_TRUE(scene) << scene.error();
    EXPECT_EQ(scene->size(), 1'000'000u);
    const ViewPlane vp{24, 20, 8.0, 1.0, 100.0};  // covers the whole window coarsely (and cheaply under ASan)
    const std::size_t hits = expect_render_matches_cast<float>(*scene, vp);
    EXPECT_GT(hits, 0u);
    EXPECT_EQ(expect_render_matches_cast<double>(*scene, vp), hits);
}

TEST(Degenerate, AllObjectsIdentical) {
    SceneBuilder b;
    for (int i = 0; i < 300; ++i) b.add(SphereDesc{{0, 0, 0}, 40, {1, 0, 0}});
    for (int i = 0; i < 5; ++i) b.add(PlaneDesc{{0, 0, -10}, {0, 0, 1}, {0, 1, 0}});
    const auto scene = b.build();
    ASSERT_TRUE(scene) << scene.error();
    const ViewPlane vp{64, 48, 2.0, 1.0, 100.0};
    for (const Precision p : {Precision::f32, Precision::f64}) {
        for (const bool binning : {true, false}) {
            RenderOptions opt;
            opt.precision = p;
            opt.binning = binning;
            const auto frame = render(*scene, vp, opt);
            ASSERT_TRUE(frame);
            // Exact ties everywhere: the lowest id of each kind wins. Pixel centres are at odd
            // x, y (s = 2), so x² + y² ≡ 2 (mod 8) is never 1600: inside the disk sphere 0 at
            // t = 100 − √(1600 − x² − y²) (its front is nearer than the planes at z = −10),
            // outside it plane 300 at t = 110.
            for (int r = 0; r < vp.vres; ++r)
                for (int c = 0; c < vp.hres; ++c) {
                    const std::size_t i = std::size_t(r * vp.hres + c);
                    const double x = 2 * (c - 32 + 0.5), y = 2 * (r - 24 + 0.5), rho2 = x * x + y * y;
                    const bool in = rho2 < 1600;
                    EXPECT_EQ(frame->id[i], in ? 0 : 300) << "pixel " << r << "," << c;
                    const double t = in ? 100 - std::sqrt(1600 - rho2) : 110;
                    EXPECT_NEAR(frame->t[i], t, (p == Precision::f32 ? 1e-5 : 1e-13) * 110) << "pixel " << r << "," << c;
                }
        }
    }
    expect_render_matches_cast<float>(*scene, vp);
}

TEST(Degenerate, ObjectsFarOutsideTheView) {
    SceneBuilder b;
    b.add(SphereDesc{{1e6, 0, 0}, 10, {1, 0, 0}});     // far to the side
    b.add(SphereDesc{{0, 0, 1e6}, 10, {0, 1, 0}});     // behind the view plane
    b.add(SphereDesc{{0, -1e7, -5}, 1e3, {0, 0, 1}});  // far below
    b.add(SphereDesc{{0, 0, -1e12}, 1, {1, 1, 1}});    // straight ahead, very far, tiny
    const auto scene = b.build();
    ASSERT_TRUE(scene) << scene.error();
    const ViewPlane vp{32, 32, 1.0, 1.0, 100.0};
    EXPECT_EQ(expect_render_matches_cast<double>(*scene, vp), 4u);  // the far tiny sphere: the 4 centre pixels
    expect_render_matches_cast<float>(*scene, vp);
}

TEST(Degenerate, InvalidObjectsAreRejectedWithTheirIndex) {
    SceneBuilder b;
    for (int i = 0; i < 1000; ++i) b.add(SphereDesc{{0, 0, 0}, 1, {1, 1, 1}});
    b.add(SphereDesc{{0, 0, 0}, -1, {1, 1, 1}});
    const auto scene = b.build();
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error(), "object 1000 (sphere): radius: must be finite and > 0");
}

}  // namespace

namespace {

TEST(Degenerate, FloatRenderRefusesAViewPlaneThatOverflowsFloat) {
    const auto scene = lanecast::SceneBuilder().add(lanecast::SphereDesc{{0, 0, 0}, 1e19, {1, 1, 1}}).build(lanecast::Precisions::both);
    ASSERT_TRUE(scene) << scene.error();
    const lanecast::ViewPlane vp{1, 1, 1e39, 1.0, 100.0};
    lanecast::RenderOptions opt;
    const auto f32 = lanecast::render(*scene, vp, opt);
    ASSERT_FALSE(f32);
    EXPECT_EQ(f32.error(), "view_plane: pixel origins beyond float's range (render in double)");
    opt.precision = lanecast::Precision::f64;
    const auto f64 = lanecast::render(*scene, vp, opt);
    ASSERT_TRUE(f64) << f64.error();
    EXPECT_EQ(f64->id[0], 0);
}

}  // namespace
