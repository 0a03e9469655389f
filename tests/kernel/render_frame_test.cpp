// Frame bookkeeping of render / render_into: sizes, misses, and reuse of a frame's buffers.
#include "render_support.hpp"

#include <limits>

namespace lctest {
namespace {

TEST(RenderFrame, EmptySceneIsAllBackground) {
    for_each_config([&](const Config& c) {
        auto scene = lanecast::SceneBuilder().isa(c.isa).quadratic(c.quadratic).background({0.25f, 0.5f, 1}).build();
        ASSERT_TRUE(scene.has_value()) << scene.error();
        lanecast::ViewPlane vp;
        vp.hres = 19, vp.vres = 11;
        for (const auto precision : {lanecast::Precision::f32, lanecast::Precision::f64}) {
            const lanecast::Frame f = render_or_fail(*scene, vp, {precision});
            ASSERT_EQ(f.hres, 19);
            ASSERT_EQ(f.vres, 11);
            ASSERT_EQ(f.id.size(), 19u * 11u);
            for (std::size_t i = 0; i < f.id.size(); ++i) {
                EXPECT_EQ(f.id[i], -1);
                EXPECT_EQ(f.t[i], std::numeric_limits<double>::infinity());
                EXPECT_EQ(f.rgb[i], (lanecast::Color{0.25f, 0.5f, 1}));
            }
        }
    });
}

// render_into on a frame left over from a larger and from a smaller view gives what a fresh
// render gives.
TEST(RenderFrame, RenderIntoReusesBuffers) {
    Rng rng(test_seed());
    lanecast::ViewPlane small, large;
    small.hres = 21, small.vres = 13;
    large.hres = 70, large.vres = 50;
    const RenderScene rs = random_render_scene(rng, "reuse", small, 60, 1);
    for_each_config([&](const Config& c) {
        auto scene = builder_for(rs.objects, c).build();
        ASSERT_TRUE(scene.has_value()) << scene.error();
        const lanecast::Frame fresh = render_or_fail(*scene, small, {});
        lanecast::Frame reused;
        for (const auto& first : {large, small}) {
            ASSERT_EQ(lanecast::render_into(reused, *scene, first), lanecast::Status::ok);
            ASSERT_EQ(lanecast::render_into(reused, *scene, small), lanecast::Status::ok);
            ASSERT_EQ(reused.hres, small.hres);
            ASSERT_EQ(reused.vres, small.vres);
            ASSERT_EQ(reused.rgb.size(), fresh.rgb.size());
            EXPECT_EQ(count_differences(reused, fresh, "reused vs fresh"), 0);
            EXPECT_TRUE(reused.rgb == fresh.rgb);
        }
    });
}

}  // namespace
}  // namespace lctest
