// The built-in scenes: names, contents equal to examples/scenes/*.json, and the seeded
// procedural scenes (portable generator, golden values computed independently).
#include <lanecast/scenefile/builtin_scenes.hpp>
#include <lanecast/scenefile/random_scene.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace lanecast::scenefile;

const std::vector<std::string> kNames = {"chapter3-opener", "fig3-18-red-sphere", "fig3-20-two-spheres-plane",
                                         "fig3-21-two-spheres-plane-300", "random-1000", "random-100000",
                                         "chapter3-opener-pinhole", "random-100000-pinhole"};

TEST(BuiltinScenes, Names) { EXPECT_EQ(builtin_scene_names(), kNames); }

/// Messages about a built-in scene name it, not a file the user does not have.
TEST(BuiltinScenes, OriginNamesTheBuiltin) {
    for (const auto& name : kNames) {
        const auto d = load_builtin(name);
        ASSERT_TRUE(d) << d.error();
        EXPECT_EQ(d->origin, "built-in scene " + name);
    }
}

TEST(BuiltinScenes, SizesAndResolutions) {
    const std::vector<std::size_t> objects = {35, 1, 3, 3, 1000, 100000, 35, 100000};
    const std::vector<int> resolution = {400, 200, 200, 300, 400, 400, 400, 400};
    for (std::size_t i = 0; i < kNames.size(); ++i) {
        SCOPED_TRACE(kNames[i]);
        const auto d = load_builtin(kNames[i]);
        ASSERT_TRUE(d) << d.error();
        EXPECT_EQ(d->name, kNames[i]);
        EXPECT_FALSE(d->source.empty());
        EXPECT_EQ(d->object_count, objects[i]);
        EXPECT_EQ(d->view.hres, resolution[i]);
        EXPECT_EQ(d->view.vres, resolution[i]);
        const auto scene = build_scene(*d);
        ASSERT_TRUE(scene) << scene.error();
        EXPECT_EQ(scene->size(), objects[i]);
    }
}

/// The pinhole built-ins are their base scene through a valid pinhole camera; the others are orthographic.
TEST(BuiltinScenes, PinholeScenesHaveAValidCamera) {
    for (const auto& name : kNames) {
        SCOPED_TRACE(name);
        const auto d = load_builtin(name);
        ASSERT_TRUE(d) << d.error();
        const bool pinhole = name.ends_with("-pinhole");
        EXPECT_EQ(d->camera.projection, pinhole ? lanecast::Projection::pinhole : lanecast::Projection::orthographic);
        EXPECT_EQ(lanecast::check_camera(d->camera), "");
        if (!pinhole) continue;
        const auto base = load_builtin(name.substr(0, name.size() - 8));
        ASSERT_TRUE(base);
        EXPECT_EQ(d->object_count, base->object_count);
        EXPECT_EQ(d->source.rfind(base->source + "; pinhole camera, eye (", 0), 0u) << d->source;
    }
}

/// The embedded text is the copied file: same description, same objects.
TEST(BuiltinScenes, EmbeddedEqualsTheFiles) {
    for (std::size_t i = 0; i < 4; ++i) {
        SCOPED_TRACE(kNames[i]);
        const auto file = load_scene_file(std::string(LANECAST_SCENES_DIR) + "/" + kNames[i] + ".json");
        const auto builtin = load_builtin(kNames[i]);
        ASSERT_TRUE(file) << file.error();
        ASSERT_TRUE(builtin) << builtin.error();
        EXPECT_EQ(builtin->source, file->source);
        EXPECT_EQ(builtin->view.pixel_size, file->view.pixel_size);
        const auto a = build_scene(*file);
        const auto b = build_scene(*builtin);
        ASSERT_TRUE(a && b);
        ASSERT_EQ(a->size(), b->size());
        for (int id = 0; id < int(a->size()); ++id) {
            ASSERT_EQ(a->is_sphere(id), b->is_sphere(id));
            EXPECT_EQ(a->color(id), b->color(id));
            if (a->is_sphere(id)) {
                EXPECT_EQ(a->sphere(id).center.x, b->sphere(id).center.x);
                EXPECT_EQ(a->sphere(id).radius, b->sphere(id).radius);
            }
        }
    }
}

TEST(BuiltinScenes, LoadSceneChoosesFileOrName) {
    EXPECT_EQ(load_scene("fig3-18-red-sphere")->object_count, 1u);
    EXPECT_EQ(load_scene(std::string(LANECAST_SCENES_DIR) + "/fig3-20-two-spheres-plane.json")->object_count, 3u);
    const auto unknown = load_scene("fig9");
    ASSERT_FALSE(unknown);
    EXPECT_EQ(unknown.error(),
              "unknown scene \"fig9\" (not a file; built-in scenes: chapter3-opener, fig3-18-red-sphere, "
              "fig3-20-two-spheres-plane, fig3-21-two-spheres-plane-300, random-1000, random-100000, "
              "chapter3-opener-pinhole, random-100000-pinhole)");
    const auto missing = load_scene("fig9.json");
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error(), "fig9.json: cannot open: No such file or directory");
}

TEST(SplitMix64, GoldenValues) {
    SplitMix64 zero(0);  // Vigna's splitmix64.c, seed 0
    EXPECT_EQ(zero.next(), 0xe220a8397b1dcdafULL);
    EXPECT_EQ(zero.next(), 0x6e789e6aa1b965f4ULL);
    EXPECT_EQ(zero.next(), 0x06c45d188009454fULL);
    SplitMix64 s(1000);
    EXPECT_EQ(s.next(), 0x3c1eba8b4dccc148ULL);
    EXPECT_EQ(s.uniform(), double(0xd07a9d82d4f4bbafULL >> 11) * 0x1.0p-53);
}

TEST(RandomScene, FirstSphereIsGolden) {
    const auto d = load_builtin("random-1000");
    ASSERT_TRUE(d) << d.error();
    const auto scene = build_scene(*d);
    ASSERT_TRUE(scene) << scene.error();
    const auto s = scene->sphere(0);  // from seed 1000, computed in Python
    EXPECT_EQ(s.center.x, -53.03122348599576);
    EXPECT_EQ(s.center.y, 62.87419213130414);
    EXPECT_EQ(s.center.z, -6.646673230764492);
    EXPECT_EQ(s.radius, 0.8098273852095296);
}

TEST(RandomScene, InsideTheWindowAndDeterministic) {
    const auto a = build_scene(make_random_scene(500, 7));
    const auto b = build_scene(make_random_scene(500, 7));
    const auto c = build_scene(make_random_scene(500, 8));
    ASSERT_TRUE(a && b && c);
    for (int id = 0; id < 500; ++id) {
        SCOPED_TRACE("seed 7, sphere " + std::to_string(id));
        const auto s = a->sphere(id);
        EXPECT_TRUE(s.center.x >= -100 && s.center.x <= 100 && s.center.y >= -100 && s.center.y <= 100);
        EXPECT_TRUE(s.center.z >= -200 && s.center.z <= 50);
        EXPECT_TRUE(s.radius >= 0.5 && s.radius <= 1.5);
        const auto col = a->color(id);
        EXPECT_TRUE(col.r >= 0.2f && col.r <= 1.0f && col.g >= 0.2f && col.b <= 1.0f);
        EXPECT_EQ(s.center.x, b->sphere(id).center.x);
        EXPECT_EQ(a->color(id), b->color(id));
    }
    EXPECT_NE(a->sphere(0).center.x, c->sphere(0).center.x);
}

}  // namespace
