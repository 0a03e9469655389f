// The display step (sec. 3.8): tone mapping (max-to-one, clamp-to-colour), gamma and the 8-bit
// mapping of display() equal the reference's display_pixel byte for byte, and render_image
// equals display(render(...)) for every tracer, gamma and tone map.
#include "oracle.hpp"
#include "render_support.hpp"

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

TEST(RenderDisplay, MatchesReferenceDisplayPixel) {
    lanecast::ViewPlane vp;
    const lanecast::Scene scene = colourful(vp);
    for (const double gamma : {1.0, 2.2, 0.45})
        for (const ToneMap tone : {ToneMap::max_to_one, ToneMap::clamp_to_colour}) {
            SCOPED_TRACE("gamma " + std::to_string(gamma) + (tone == ToneMap::max_to_one ? " max-to-one" : " clamp"));
            vp.gamma = gamma;
            auto world = make_ref_world<double, double>(scene, lanecast::Quadratic::stable);
            world->vp.set_hres(vp.hres), world->vp.set_vres(vp.vres), world->vp.set_pixel_size(vp.pixel_size);
            world->vp.set_gamma(gamma), world->vp.set_zw(vp.zw);
            world->vp.set_tone_map(tone == ToneMap::max_to_one ? scalar_ref::ToneMap::max_to_one
                                                               : scalar_ref::ToneMap::clamp_to_colour);
            const auto ref = world->render_scene();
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

}  // namespace
}  // namespace lctest
