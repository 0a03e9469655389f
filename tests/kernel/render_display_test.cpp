// The display step (sec. 3.8): tone mapping (max-to-one, clamp-to-colour), gamma and the 8-bit
// mapping of display() equal the reference's display_pixel byte for byte, and render_image
// equals display(render(...)) for every tracer, gamma and tone map.
#include "oracle.hpp"
#include "render_support.hpp"
#include "test_config.hpp"

#include <random>

namespace lctest {
namespace {

using lanecast::ToneMap;

// Overlapping spheres of in-gamut and out-of-gamut colours on a plane, 45×31 pixels.
lanecast::Scene colourful(lanecast::ViewPlane& vp) {
    vp.hres = 45, vp.vres = 31, vp.pixel_size = 1;
    const std::vector<std::pair<ObjectDesc, lanecast::Color>> objects = {
        {plane({0, 0, -50}, {0, 0.2, 1}), {0.2f, 0.3f, 0.4f}}, {sphere({-10, 0, 0}, 12), {2.0f, 0.5f, 0.0f}},
        {sphere({10, 3, 0}, 10), {0.9f, 0.1f, 0.7f}},          {sphere({0, -8, 20}, 7), {1.0f, 1.5f, 3.0f}},
        {sphere({18, -12, 0}, 5), {1.0f, 1.0f, 1.0f}},
    };
    lanecast::SceneBuilder b;
    for (auto [o, c] : objects) {
        if (o.is_sphere) o.sphere.color = c, b.add(o.sphere);
        else o.plane.color = c, b.add(o.plane);
    }
    auto scene = b.background({0.05f, 0.0f, 0.1f}).build();
    EXPECT_TRUE(scene.has_value()) << scene.error();
    return std::move(scene).value();
}

// The reference's render of `scene` through `vp` with `tone`: ids and display bytes.
auto reference_render(const lanecast::Scene& scene, const lanecast::ViewPlane& vp, ToneMap tone) {
    auto world = make_ref_world<double, double>(scene, lanecast::Quadratic::stable);
    world->vp.set_hres(vp.hres), world->vp.set_vres(vp.vres), world->vp.set_pixel_size(vp.pixel_size);
    world->vp.set_gamma(vp.gamma), world->vp.set_zw(vp.zw);
    world->vp.set_tone_map(tone == ToneMap::max_to_one ? scalar_ref::ToneMap::max_to_one
                                                       : scalar_ref::ToneMap::clamp_to_colour);
    return world->render_scene();
}

TEST(RenderDisplay, MatchesReferenceDisplayPixel) {
    lanecast::ViewPlane vp;
    const lanecast::Scene scene = colourful(vp);
    for (const double gamma : {1.0, 2.2, 0.45})
        for (const ToneMap tone : {ToneMap::max_to_one, ToneMap::clamp_to_colour}) {
            SCOPED_TRACE("gamma " + std::to_string(gamma) + (tone == ToneMap::max_to_one ? " max-to-one" : " clamp"));
            vp.gamma = gamma;
            const auto ref = reference_render(scene, vp, tone);
            for (const auto precision : {lanecast::Precision::f32, lanecast::Precision::f64}) {
                const lanecast::Frame f = render_or_fail(scene, vp, {precision});
                ASSERT_EQ(f.id, ref.id);
                const lanecast::Image8 img = lanecast::display(f, gamma, tone);
                EXPECT_EQ(img.width, vp.hres);
                EXPECT_EQ(img.height, vp.vres);
                EXPECT_TRUE(img.rgb == ref.rgb8) << "display() vs the reference's display_pixel";
                lanecast::Image8 direct;
                ASSERT_EQ(lanecast::render_image(direct, scene, vp, {precision}, tone), lanecast::Status::ok);
                EXPECT_TRUE(direct.rgb == img.rgb) << "render_image vs display(render(...))";
            }
        }
}

TEST(RenderDisplay, RenderImageEqualsDisplayForEveryTracer) {
    lanecast::ViewPlane vp;
    const lanecast::Scene scene = colourful(vp);
    vp.gamma = 1.8;
    for (const lanecast::Tracer tracer :
         {lanecast::Tracer::colour, lanecast::Tracer::depth, lanecast::Tracer::normal, lanecast::Tracer::id}) {
        const lanecast::RenderOptions opt{lanecast::Precision::f32, tracer};
        const lanecast::Frame f = render_or_fail(scene, vp, opt);
        lanecast::Image8 direct;
        ASSERT_EQ(lanecast::render_image(direct, scene, vp, opt), lanecast::Status::ok);
        EXPECT_TRUE(direct.rgb == lanecast::display(f, vp.gamma).rgb) << "tracer " << int(tracer);
    }
}

// display() on several threads (its rows split between them, each row starting its own run of
// equal colours): the same bytes as the reference's, on a frame large enough for the team.
TEST(RenderDisplay, ThreadsGiveTheReferenceBytes) {
    lanecast::ViewPlane vp;
    const lanecast::Scene scene = colourful(vp);
    vp.hres = 200, vp.vres = 150, vp.pixel_size = 0.225, vp.gamma = 2.2;
    for (const ToneMap tone : {ToneMap::max_to_one, ToneMap::clamp_to_colour}) {
        const auto ref = reference_render(scene, vp, tone);
        const lanecast::Frame f = render_or_fail(scene, vp, {lanecast::Precision::f64});
        ASSERT_EQ(f.id, ref.id);
        for (const int threads : {1, 2, 3, 7, 0, -1}) {
            const lanecast::Image8 img = lanecast::display(f, vp.gamma, tone, threads);
            EXPECT_TRUE(img.rgb == ref.rgb8) << "display() on " << threads << " threads vs the reference";
        }
        lanecast::Image8 direct;
        const lanecast::RenderOptions opt{lanecast::Precision::f64, lanecast::Tracer::normal, 2};
        ASSERT_EQ(lanecast::render_image(direct, scene, vp, opt, tone), lanecast::Status::ok);
        EXPECT_TRUE(direct.rgb == lanecast::display(render_or_fail(scene, vp, opt), vp.gamma, tone).rgb)
            << "render_image (normal tracer, 2 threads) vs display(render(...))";
    }
}

// A frame of random colours in runs of random length (a run may cross rows): every thread
// count maps it to the bytes one thread does.
TEST(RenderDisplay, ThreadsAgreeOnRandomRuns) {
    const std::uint64_t seed = test_seed();
    std::mt19937_64 g(seed);
    lanecast::Frame f;
    f.hres = 173, f.vres = 121;
    f.rgb.resize(std::size_t(f.hres) * std::size_t(f.vres));
    std::uniform_real_distribution<float> colour(0.0f, 1.6f);
    for (std::size_t i = 0; i < f.rgb.size();) {
        const lanecast::Color c{colour(g), colour(g), colour(g)};
        for (std::size_t run = 1 + g() % 400; run > 0 && i < f.rgb.size(); --run) f.rgb[i++] = c;
    }
    const lanecast::Image8 one = lanecast::display(f, 1.8, ToneMap::max_to_one, 1);
    ASSERT_EQ(one.rgb.size(), f.rgb.size() * 3);
    for (const int threads : {2, 3, 5, 0})
        EXPECT_TRUE(lanecast::display(f, 1.8, ToneMap::max_to_one, threads).rgb == one.rgb)
            << threads << " threads; LANECAST_TEST_SEED=" << seed;
}

}  // namespace
}  // namespace lctest
