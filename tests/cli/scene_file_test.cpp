// Unit tests of the JSON scene parser: defaults, values, and one exact message per error kind.
#include <lanecast/scenefile/scene_file.hpp>

#include <gtest/gtest.h>

#include <cctype>
#include <ostream>
#include <string>
#include <vector>

namespace {

using lanecast::scenefile::build_scene;
using lanecast::scenefile::load_scene_file;
using lanecast::scenefile::parse_scene;

const char* const kFigure320 = R"({
  "name": "two", "source": "test",
  "view_plane": {"hres": 301, "vres": 7, "pixel_size": 0.25, "gamma": 2.2, "zw": 50},
  "background": [0.5, 0.25, 0], "epsilon": 0.001,
  "objects": [
    {"type": "sphere", "center": [0, -25, 0.1], "radius": 80.0, "color": [1, 0, 0]},
    {"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 2], "color": [0.0, 0.3, 0.0]} ] })";

void expect_view(const lanecast::ViewPlane& got, const lanecast::ViewPlane& want) {
    EXPECT_EQ(got.hres, want.hres);
    EXPECT_EQ(got.vres, want.vres);
    EXPECT_EQ(got.pixel_size, want.pixel_size);
    EXPECT_EQ(got.gamma, want.gamma);
    EXPECT_EQ(got.zw, want.zw);
}

TEST(SceneFile, ReadsEveryField) {
    const auto d = parse_scene(kFigure320, "dir/f.json");
    ASSERT_TRUE(d) << d.error();
    EXPECT_EQ(d->name, "two");
    EXPECT_EQ(d->source, "test");
    EXPECT_EQ(d->origin, "dir/f.json");
    expect_view(d->view, {301, 7, 0.25, 2.2, 50.0});
    EXPECT_EQ(d->object_count, 2u);
    const auto scene = build_scene(*d);
    ASSERT_TRUE(scene) << scene.error();
    ASSERT_EQ(scene->size(), 2u);
    EXPECT_EQ(scene->sphere(0).center.z, 0.1);
    EXPECT_EQ(scene->sphere(0).radius, 80.0);
    EXPECT_EQ(scene->color(0), (lanecast::Color{1, 0, 0}));
    EXPECT_EQ(scene->plane(1).normal.z, 1.0);  // normalized at build
    EXPECT_EQ(scene->color(1), (lanecast::Color{0, 0.3f, 0}));
    EXPECT_EQ(scene->background(), (lanecast::Color{0.5f, 0.25f, 0}));
    EXPECT_EQ(scene->epsilon(), 0.001);
}

TEST(SceneFile, DefaultsOfDesignSection11) {
    const auto d = parse_scene(R"({"objects": []})", "some/dir/minimal.json");
    ASSERT_TRUE(d) << d.error();
    EXPECT_EQ(d->name, "minimal");
    EXPECT_EQ(d->source, "");
    expect_view(d->view, {200, 200, 1.0, 1.0, 100.0});
    const auto scene = build_scene(*d, lanecast::Precisions::double_only, lanecast::Quadratic::textbook);
    ASSERT_TRUE(scene) << scene.error();
    EXPECT_EQ(scene->size(), 0u);
    EXPECT_EQ(scene->epsilon(), 1e-6);
    EXPECT_EQ(scene->background(), lanecast::Color{});
    EXPECT_EQ(scene->quadratic(), lanecast::Quadratic::textbook);
    EXPECT_FALSE(scene->supports_float());
}

struct BadScene {
    const char* json;
    const char* message;
};

class SceneFileError : public ::testing::TestWithParam<BadScene> {};

// Stable test names and listings (no pointer bytes): the case number and the message's words.
std::string scene_case_name(const ::testing::TestParamInfo<BadScene>& info) {
    std::string name = "case" + std::to_string(info.index) + "_";
    for (const char* c = info.param.message; *c != '\0' && name.size() < 56; ++c)
        if (std::isalnum(static_cast<unsigned char>(*c))) name += *c;
        else if (name.back() != '_') name += '_';
    return name;
}

void PrintTo(const BadScene& c, std::ostream* os) { *os << c.message; }


TEST_P(SceneFileError, ExactOneLineMessage) {
    const auto d = parse_scene(GetParam().json, "f.json");
    ASSERT_FALSE(d) << GetParam().json;
    EXPECT_EQ(d.error(), GetParam().message);
    EXPECT_EQ(d.error().find('\n'), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Messages, SceneFileError, ::testing::Values(
    BadScene{"{\n  \"objects\": [\n  }", "f.json: line 3, column 3: syntax error while parsing value - unexpected '}'; expected '[', '{', or a literal"},
    BadScene{"", "f.json: line 1, column 1: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal"},
    BadScene{R"({"objects": [], "epsilon": 1e400})", "f.json: number overflow parsing '1e400'"},
    BadScene{R"([])", "f.json: expected a JSON object at the top level"},
    BadScene{R"({})", "f.json: missing key \"objects\""},
    BadScene{R"({"objects": [], "foo": 1})", "f.json: unknown key \"foo\""},
    BadScene{R"({"objects": [], "objects": []})", "f.json: duplicate key \"objects\""},
    BadScene{R"({"objects": {}})", "f.json: objects: expected an array"},
    BadScene{R"({"objects": [3]})", "f.json: objects[0]: expected an object"},
    BadScene{R"({"objects": [], "name": 3})", "f.json: name: expected a string"},
    BadScene{R"({"objects": [], "view_plane": 3})", "f.json: view_plane: expected an object"},
    BadScene{R"({"objects": [], "view_plane": {"hress": 3}})", "f.json: view_plane: unknown key \"hress\""},
    BadScene{R"({"objects": [], "view_plane": {"hres": 200.5}})", "f.json: view_plane: hres: expected an integer in 1..2147483647"},
    BadScene{R"({"objects": [], "view_plane": {"hres": 200.0}})", "f.json: view_plane: hres: expected an integer in 1..2147483647"},
    BadScene{R"({"objects": [], "view_plane": {"vres": 0}})", "f.json: view_plane: vres: expected an integer in 1..2147483647"},
    BadScene{R"({"objects": [], "view_plane": {"vres": -3}})", "f.json: view_plane: vres: expected an integer in 1..2147483647"},
    BadScene{R"({"objects": [], "view_plane": {"vres": 3000000000}})", "f.json: view_plane: vres: expected an integer in 1..2147483647"},
    BadScene{R"({"objects": [], "view_plane": {"vres": "200"}})", "f.json: view_plane: vres: expected an integer in 1..2147483647"},
    BadScene{R"({"objects": [], "view_plane": {"pixel_size": 0}})", "f.json: view_plane: pixel_size: must be > 0"},
    BadScene{R"({"objects": [], "view_plane": {"gamma": -1}})", "f.json: view_plane: gamma: must be > 0"},
    BadScene{R"({"objects": [], "view_plane": {"zw": "x"}})", "f.json: view_plane: zw: expected a number"},
    BadScene{R"({"objects": [], "background": [-1, 0, 0]})", "f.json: background: components must be finite and >= 0"},
    BadScene{R"({"objects": [], "background": [1e300, 0, 0]})", "f.json: background: components must be finite and >= 0"},
    BadScene{R"({"objects": [], "background": [0, 0]})", "f.json: background: expected an array of 3 numbers, got 2 elements"},
    BadScene{R"({"objects": [], "epsilon": -1})", "f.json: epsilon: must be >= 0"},
    BadScene{R"({"objects": [{"center": [0, 0, 0]}]})", "f.json: objects[0]: missing key \"type\""},
    BadScene{R"({"objects": [{"type": 3}]})", "f.json: objects[0]: type: expected a string"},
    BadScene{R"({"objects": [{"type": "cube"}]})", "f.json: objects[0]: type: expected \"sphere\", \"plane\" or \"sphere_array\", got \"cube\""},
    BadScene{R"({"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1}]})", "f.json: objects[0]: missing key \"color\""},
    BadScene{R"({"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "color": [1, 1, 1]},
                             {"type": "sphere", "center": [0, 0, 0], "radius": "big", "color": [1, 1, 1]}]})",
             "f.json: objects[1]: radius: expected a number"},
    BadScene{R"({"objects": [{"type": "sphere", "center": [1, 2], "radius": 1, "color": [1, 1, 1]}]})",
             "f.json: objects[0]: center: expected an array of 3 numbers, got 2 elements"},
    BadScene{R"({"objects": [{"type": "sphere", "center": [1, 2, "z"], "radius": 1, "color": [1, 1, 1]}]})",
             "f.json: objects[0]: center: expected an array of 3 numbers"},
    BadScene{R"({"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "color": [1, 1, 1], "normal": [0, 1, 0]}]})",
             "f.json: objects[0]: unknown key \"normal\""},
    BadScene{R"({"objects": [{"type": "plane", "point": [0, 0, 0], "color": [1, 1, 1]}]})",
             "f.json: objects[0]: missing key \"normal\""},
    BadScene{R"({"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "radius": 2, "color": [1, 1, 1]}]})",
             "f.json: duplicate key \"radius\""},
    BadScene{R"({"objects": [], "camera": {"type": "fisheye"}})",
             "f.json: camera: type: expected \"orthographic\" or \"pinhole\", got \"fisheye\""},
    BadScene{R"({"objects": [], "camera": {"type": "orthographic", "eye": [0, 0, 1]}})", "f.json: camera: unknown key \"eye\""},
    BadScene{R"({"objects": [], "camera": {"type": "pinhole", "eye": [0, 0, 1], "distance": 1}})",
             "f.json: camera: missing key \"look_at\""},
    BadScene{R"({"objects": [], "camera": {"type": "pinhole", "eye": [0, 0, 1], "look_at": [0, 0, 0]}})",
             "f.json: camera: missing key \"distance\""},
    BadScene{R"({"objects": [], "camera": {"type": "pinhole", "eye": [0, 0, 1], "look_at": [0, 0], "distance": 1}})",
             "f.json: camera: look_at: expected an array of 3 numbers, got 2 elements"},
    BadScene{R"({"objects": [], "camera": {"type": "pinhole", "eye": [0, 0, 1], "look_at": [0, 0, 0], "distance": "far"}})",
             "f.json: camera: distance: expected a number"},
    BadScene{R"({"objects": [], "camera": {"type": "pinhole", "eye": [0, 0, 1], "look_at": [0, 0, 0], "distance": 1, "fov": 3}})",
             "f.json: camera: unknown key \"fov\""},
    BadScene{R"({"objects": [], "camera": {"type": "pinhole", "eye": [1, 2, 3], "look_at": [1, 2, 3], "distance": 1}})",
             "f.json: camera: eye equals look_at"},
    BadScene{R"({"objects": [], "camera": {"type": "pinhole", "eye": [0, 5, 0], "look_at": [0, 0, 0], "distance": 1}})",
             "f.json: camera: up is parallel to eye - look_at"},
    BadScene{R"({"objects": [], "camera": {"type": "pinhole", "eye": [0, 0, 5], "look_at": [0, 0, 0], "distance": 0}})",
             "f.json: camera: distance must be finite and > 0"},
    BadScene{R"({"objects": [], "camera": {"type": "pinhole", "eye": [0, 0, 5], "look_at": [0, 0, 0], "distance": 1, "zoom": -1}})",
             "f.json: camera: zoom must be finite and > 0"},
    BadScene{R"({"objects": [], "camera": 3})", "f.json: camera: expected an object"},
    // A key holding an escaped newline is written escaped, on one line (found by fuzz_scene_json).
    BadScene{"{\"N8l\\necat9s\": []}\n\n", "f.json: unknown key \"N8l\\necat9s\""},
    BadScene{"{\"objects\": [], \"a\\nb\": 1, \"a\\nb\": 2}", "f.json: duplicate key \"a\\nb\""},
    BadScene{"{\"objects\": [{\"type\": \"cone\\n\"}]}", "f.json: objects[0]: type: expected \"sphere\", \"plane\" or \"sphere_array\", got \"cone\\n\""}),
    scene_case_name);

std::vector<double> xyz(const lanecast::Vec3& v) { return {v.x, v.y, v.z}; }

TEST(SceneFile, CameraDefaultsAndValues) {
    const auto none = parse_scene(R"({"objects": []})", "f.json");
    ASSERT_TRUE(none) << none.error();
    EXPECT_EQ(none->camera.projection, lanecast::Projection::orthographic);
    const auto ortho = parse_scene(R"({"objects": [], "camera": {"type": "orthographic"}})", "f.json");
    ASSERT_TRUE(ortho) << ortho.error();
    EXPECT_EQ(ortho->camera.projection, lanecast::Projection::orthographic);
    const auto pin = parse_scene(
        R"({"objects": [], "camera": {"type": "pinhole", "eye": [1, 2, 500], "look_at": [0, 0, -3], "distance": 250}})", "f.json");
    ASSERT_TRUE(pin) << pin.error();
    const lanecast::PinholeCamera& c = pin->camera.pinhole;
    EXPECT_EQ(pin->camera.projection, lanecast::Projection::pinhole);
    EXPECT_EQ(xyz(c.eye), (std::vector<double>{1, 2, 500}));
    EXPECT_EQ(xyz(c.look_at), (std::vector<double>{0, 0, -3}));
    EXPECT_EQ(xyz(c.up), (std::vector<double>{0, 1, 0}));  // defaults
    EXPECT_EQ(c.distance, 250.0);
    EXPECT_EQ(c.zoom, 1.0);
    const auto all = parse_scene(R"({"objects": [], "camera": {"type": "pinhole", "eye": [0, 0, 5], "look_at": [0, 0, 0],
                                    "up": [1, 0, 0], "distance": 2, "zoom": 4}})", "f.json");
    ASSERT_TRUE(all) << all.error();
    EXPECT_EQ(xyz(all->camera.pinhole.up), (std::vector<double>{1, 0, 0}));
    EXPECT_EQ(all->camera.pinhole.zoom, 4.0);
}

TEST(SceneFile, BuildErrorsNameTheFileAndTheObject) {
    const auto d = parse_scene(R"({"objects": [
        {"type": "sphere", "center": [0, 0, 0], "radius": 1, "color": [1, 1, 1]},
        {"type": "sphere", "center": [0, 0, 0], "radius": -1, "color": [1, 1, 1]}]})", "neg.json");
    ASSERT_TRUE(d) << d.error();
    const auto scene = build_scene(*d);
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().rfind("neg.json: object 1 (sphere): radius", 0), 0u) << scene.error();
    EXPECT_EQ(scene.code(), lanecast::ErrorCode::invalid_object);  // the builder's code, kept

    const auto p = parse_scene(R"({"objects": [
        {"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 0], "color": [1, 1, 1]}]})", "zero.json");
    ASSERT_TRUE(p) << p.error();
    const auto plane = build_scene(*p);
    ASSERT_FALSE(plane);
    EXPECT_EQ(plane.error().rfind("zero.json: object 0 (plane): normal", 0), 0u) << plane.error();
    EXPECT_EQ(plane.code(), lanecast::ErrorCode::invalid_object);
}

TEST(SceneFile, FloatOverflowIsRefusedOnlyForFloat) {
    const auto d = parse_scene(R"({"objects": [
        {"type": "sphere", "center": [1e20, 0, 0], "radius": 1, "color": [1, 1, 1]}]})", "big.json");
    ASSERT_TRUE(d) << d.error();
    EXPECT_TRUE(build_scene(*d, lanecast::Precisions::double_only));
    const auto f = build_scene(*d, lanecast::Precisions::float_only);
    ASSERT_FALSE(f);
    EXPECT_EQ(f.error().rfind("big.json: ", 0), 0u) << f.error();
    EXPECT_EQ(f.code(), lanecast::ErrorCode::beyond_float_range);
}

TEST(SceneFile, MissingFileIsNamed) {
    const auto d = load_scene_file("/nonexistent-dir/scene.json");
    ASSERT_FALSE(d);
    EXPECT_EQ(d.error(), "/nonexistent-dir/scene.json: cannot open: No such file or directory");
}

}  // namespace
