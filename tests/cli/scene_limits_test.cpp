// What a scene file may not hold beyond the format's rules (docs/design.md §17): NUL bytes, more
// bytes or objects than SceneLimits allows, duplicate keys at any depth; and the order of
// errors, which the streamed parse must keep: the JSON text, the top level, then the objects.
#include "temp_dir.hpp"

#include <lanecast/scenefile/scene_file.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

using lanecast::scenefile::load_scene_file;
using lanecast::scenefile::parse_scene;
using lanecast::scenefile::SceneLimits;
using lanecast::testing::TempDir;

const std::string kLimitSphere = R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "color": [1, 1, 1]})";

/// The error of parsing `json` as "f.json", or "" if it parses.
std::string parse_error(const std::string& json, const SceneLimits& limits = {}) {
    const auto d = parse_scene(json, "f.json", limits);
    return d ? "" : d.error();
}

TEST(SceneLimits, Defaults) {
    EXPECT_EQ(SceneLimits{}.max_bytes, 1073741824u);
    EXPECT_EQ(SceneLimits{}.max_objects, 10000000u);
}

TEST(SceneNul, AnywhereIsAnErrorNamingItsOffset) {
    using namespace std::string_literals;
    EXPECT_EQ(parse_error("\0{\"objects\": []}"s), "f.json: NUL byte at offset 0");
    EXPECT_EQ(parse_error("{\"objects\": [\0]}"s), "f.json: NUL byte at offset 13");
    EXPECT_EQ(parse_error("{\"name\": \"a\0b\", \"objects\": []}"s), "f.json: NUL byte at offset 11");
    // A valid scene followed by a NUL and garbage used to load: the parser stopped at the NUL.
    EXPECT_EQ(parse_error("{\"objects\": []}\0garbage"s), "f.json: NUL byte at offset 15");
    EXPECT_EQ(parse_error("{\"objects\": []}\0"s), "f.json: NUL byte at offset 15");
}

TEST(SceneNul, InAFileAndInItsPath) {
    using namespace std::string_literals;
    const TempDir dir;
    const std::string path = dir.write("nul.json", "{\"objects\": [" + kLimitSphere + "]}\0{"s);
    const auto d = load_scene_file(path);
    ASSERT_FALSE(d);
    EXPECT_EQ(d.error(), path + ": NUL byte at offset " + std::to_string(kLimitSphere.size() + 15));
    // Beyond the first block the reader reads (64 KiB): the offset counts from the file's start.
    const std::string padded = "{\"objects\": []" + std::string(100000, ' ') + "}";
    const auto late = load_scene_file(dir.write("late.json", padded + "\0"s));
    ASSERT_FALSE(late);
    EXPECT_EQ(late.error(), dir.file("late.json") + ": NUL byte at offset " + std::to_string(padded.size()));
    // fopen would open "good.json" for "good.json\0x".
    const std::string good = dir.write("good.json", R"({"objects": []})");
    ASSERT_TRUE(load_scene_file(good));
    const auto cut = load_scene_file(good + "\0x"s);
    ASSERT_FALSE(cut);
    EXPECT_EQ(cut.error(), good + ": a path cannot hold a NUL byte");
}

TEST(SceneSizeLimit, BytesBeyondTheLimit) {
    const std::string json = R"({"objects": []})";  // 15 bytes
    EXPECT_EQ(parse_error(json, {.max_bytes = 15}), "");
    EXPECT_EQ(parse_error(json, {.max_bytes = 14}), "f.json: larger than the limit of 14 bytes");
    const TempDir dir;
    const std::string path = dir.write("s.json", json);
    EXPECT_TRUE(load_scene_file(path, {.max_bytes = 15}));
    const auto d = load_scene_file(path, {.max_bytes = 14});
    ASSERT_FALSE(d);
    EXPECT_EQ(d.error(), path + ": larger than the limit of 14 bytes");
}

TEST(SceneSizeLimit, ObjectsBeyondTheLimit) {
    const std::string two = "{\"objects\": [" + kLimitSphere + ", " + kLimitSphere + "]}";
    EXPECT_EQ(parse_error(two, {.max_objects = 2}), "");
    EXPECT_EQ(parse_error(two, {.max_objects = 1}), "f.json: objects: more than the limit of 1 objects");
    EXPECT_EQ(parse_error(R"({"objects": [1, 2]})", {.max_objects = 1}),
              "f.json: objects: more than the limit of 1 objects");
    EXPECT_EQ(parse_error(R"({"objects": []})", {.max_objects = 0}), "");
    // Only the top-level "objects" array counts.
    EXPECT_EQ(parse_error(R"({"objects": [], "background": [0, 0, 0]})", {.max_objects = 1}), "");
}

class SceneDuplicateKeyAtDepth : public ::testing::TestWithParam<const char*> {};

TEST_P(SceneDuplicateKeyAtDepth, RejectedAtEveryDepth) {
    EXPECT_EQ(parse_error(GetParam()), "f.json: duplicate key \"a\"") << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Depths, SceneDuplicateKeyAtDepth, ::testing::Values(
    R"({"objects": [], "a": 1, "a": 2})",
    R"({"objects": [], "view_plane": {"a": 1, "a": 1}})",
    R"({"objects": [], "camera": {"type": "orthographic", "a": {}, "a": {}}})",
    R"({"objects": [{"a": 1, "a": 1}]})",
    R"({"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "color": [1, 1, 1]}, {"a": 1, "type": "sphere", "a": 1}]})",
    R"({"objects": [{"type": "sphere", "center": [{"a": 1, "a": 1}, 0, 0], "radius": 1, "color": [1, 1, 1]}]})",
    R"({"objects": [[[{"b": [{"a": 1, "a": [2]}]}]]]})",
    R"({"x": {"y": {"z": {"a": null, "a": null}}}, "objects": []})",
    R"([{"a": 1, "a": 2}])"));

TEST(SceneDuplicateKey, ObjectsTwice) {
    EXPECT_EQ(parse_error("{\"objects\": [" + kLimitSphere + "], \"objects\": [" + kLimitSphere + "]}"),
              "f.json: duplicate key \"objects\"");
}

/// Objects are read as they are parsed; their errors still come after the text's and the top level's.
TEST(SceneErrorOrder, TextThenTopLevelThenObjectsInOrder) {
    const std::string bad0 = R"({"type": "cube"})";
    const std::string bad1 = R"({"type": "sphere"})";
    EXPECT_EQ(parse_error("{\"objects\": [" + bad0 + ", 3 4]}"),
              "f.json: line 1, column 34: syntax error while parsing array - unexpected number literal; expected ']'");
    EXPECT_EQ(parse_error("{\"objects\": [" + bad0 + "], \"x\": 1, \"x\": 2}"), "f.json: duplicate key \"x\"");
    EXPECT_EQ(parse_error("{\"objects\": [" + bad0 + "], \"zzz\": 1}"), "f.json: unknown key \"zzz\"");
    EXPECT_EQ(parse_error("{\"objects\": [" + bad0 + "], \"epsilon\": -1}"), "f.json: epsilon: must be >= 0");
    EXPECT_EQ(parse_error("{\"objects\": [" + kLimitSphere + ", " + bad1 + ", " + bad0 + "]}"),
              "f.json: objects[1]: missing key \"center\"");
    EXPECT_EQ(parse_error("{\"objects\": [" + bad0 + "]}", {.max_objects = 0}),
              "f.json: objects: more than the limit of 0 objects");
}

/// Objects streamed into the builder keep their order and values, spheres and planes mixed.
TEST(SceneStreaming, EveryObjectInFileOrder) {
    std::string json = R"({"epsilon": 0.5, "objects": [)";
    for (int i = 0; i < 1000; ++i) {
        if (i > 0) json += ", ";
        json += i % 3 == 2 ? R"({"type": "plane", "point": [0, 0, )" + std::to_string(i) + R"(], "normal": [0, 0, 1], "color": [0, 1, 0]})"
                           : R"({"type": "sphere", "center": [)" + std::to_string(i) + R"(, 0, 0], "radius": 1, "color": [1, 0, 0]})";
    }
    json += R"(], "background": [0, 0, 1]})";
    const auto d = parse_scene(json, "f.json");
    ASSERT_TRUE(d) << d.error();
    EXPECT_EQ(d->object_count, 1000u);
    const auto scene = lanecast::scenefile::build_scene(*d);
    ASSERT_TRUE(scene) << scene.error();
    ASSERT_EQ(scene->size(), 1000u);
    for (int i = 0; i < 1000; ++i) {
        ASSERT_EQ(scene->is_sphere(i), i % 3 != 2) << i;
        EXPECT_EQ(scene->is_sphere(i) ? scene->sphere(i).center.x : scene->plane(i).point.z, double(i));
    }
    EXPECT_EQ(scene->epsilon(), 0.5);
    EXPECT_EQ(scene->background(), (lanecast::Color{0, 0, 1}));
}

}  // namespace
