// Sphere arrays in scene files: {"type": "sphere_array", "npy": "p.npy"[, "colors_npy": "c.npy"]}
// (docs/design.md §11): values and ids as if written out as spheres, paths from the scene's
// directory, and one exact message per thing that can be wrong with the arrays.
#include "npy_bytes.hpp"
#include "temp_dir.hpp"

#include <lanecast/scenefile/scene_file.hpp>

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

using lanecast::scenefile::build_scene;
using lanecast::scenefile::load_scene_file;
using lanecast::scenefile::parse_scene;
using lanecast::testing::npy_file;
using lanecast::testing::npy_floats;
using lanecast::testing::TempDir;

std::string float_dict(const char* descr, std::size_t rows, std::size_t columns) {
    return "{'descr': '" + std::string(descr) + "', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
           std::to_string(columns) + "), }";
}

/// An (N, columns) .npy file of `values` in float64 (or float32 if `single`).
std::string npy_matrix(const std::vector<double>& values, std::size_t columns, bool single = false) {
    return npy_file(float_dict(single ? "<f4" : "<f8", values.size() / columns, columns), npy_floats(values, single));
}

class SphereArray : public ::testing::Test {
protected:
    SphereArray() { std::filesystem::create_directories(dir.path() / "sub"); }
    /// Writes sub/s.json holding `objects` (the inside of the array) and loads it.
    lanecast::Expected<lanecast::scenefile::SceneDescription> load(const std::string& objects,
                                                                   const lanecast::scenefile::SceneLimits& limits = {}) const {
        return load_scene_file(dir.write("sub/s.json", "{\"objects\": [" + objects + "]}"), limits);
    }
    /// The error of load(objects), with the temporary directory written as DIR.
    std::string error(const std::string& objects, const lanecast::scenefile::SceneLimits& limits = {}) const {
        const auto d = load(objects, limits);
        if (d) return "";
        std::string e = d.error();
        const std::string root = dir.path().string();
        for (auto at = e.find(root); at != std::string::npos; at = e.find(root)) e.replace(at, root.size(), "DIR");
        return e;
    }
    TempDir dir;
};

const std::vector<double> kCentresRadii = {1, 2, 3, 0.5, -4, 5.25, -6, 2, 1e-3, 0, 7, 0.125};
const std::string kArray = R"({"type": "sphere_array", "npy": "p.npy", "colors_npy": "c.npy"})";

TEST_F(SphereArray, ValuesAndIdsAsIfWrittenOut) {
    dir.write("sub/p.npy", npy_matrix(kCentresRadii, 4));
    dir.write("sub/c.npy", npy_matrix({0.25, 0.5, 1, 0, 0, 0, 2, 0.1, 0.2}, 3, true));
    const auto d = load(R"({"type": "sphere", "center": [9, 9, 9], "radius": 1, "color": [1, 0, 0]}, )" + kArray +
                        R"(, {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "color": [0, 1, 0]})");
    ASSERT_TRUE(d) << d.error();
    EXPECT_EQ(d->object_count, 5u);
    const auto scene = build_scene(*d, lanecast::Precisions::double_only);
    ASSERT_TRUE(scene) << scene.error();
    ASSERT_EQ(scene->size(), 5u);
    EXPECT_EQ(scene->sphere(0).center.x, 9.0);
    for (int i = 0; i < 3; ++i) {
        const auto s = scene->sphere(1 + i);
        EXPECT_EQ((std::vector<double>{s.center.x, s.center.y, s.center.z, s.radius}),
                  std::vector<double>(kCentresRadii.begin() + 4 * i, kCentresRadii.begin() + 4 * i + 4));
    }
    EXPECT_EQ(scene->color(1), (lanecast::Color{0.25f, 0.5f, 1}));
    EXPECT_EQ(scene->color(3), (lanecast::Color{2, 0.1f, 0.2f}));
    EXPECT_FALSE(scene->is_sphere(4));
}

TEST_F(SphereArray, Float32WithoutColorsIsWhite) {
    dir.write("sub/p.npy", npy_matrix(kCentresRadii, 4, true));
    const auto d = load(R"({"type": "sphere_array", "npy": "p.npy"})");
    ASSERT_TRUE(d) << d.error();
    const auto scene = build_scene(*d);
    ASSERT_TRUE(scene) << scene.error();
    ASSERT_EQ(scene->size(), 3u);
    EXPECT_EQ(scene->sphere(1).center.y, 5.25);
    EXPECT_EQ(scene->color(2), (lanecast::Color{1, 1, 1}));
}

TEST_F(SphereArray, PathsFromTheScenesDirectoryOrAbsolute) {
    dir.write("sub/p.npy", npy_matrix(kCentresRadii, 4));
    const auto text = R"({"objects": [{"type": "sphere_array", "npy": "p.npy"}]})";
    const auto from_origin = parse_scene(text, dir.file("sub/s.json"));
    ASSERT_TRUE(from_origin) << from_origin.error();
    EXPECT_EQ(from_origin->object_count, 3u);
    const auto absolute = load(R"({"type": "sphere_array", "npy": ")" + dir.file("sub/p.npy") + "\"}");
    ASSERT_TRUE(absolute) << absolute.error();
    EXPECT_EQ(absolute->object_count, 3u);
    // A file next to the process's working directory is not the one named.
    EXPECT_EQ(error(R"({"type": "sphere_array", "npy": "../p.npy"})"),
              "DIR/sub/s.json: objects[0]: npy: DIR/sub/../p.npy: cannot open: No such file or directory");
}

TEST_F(SphereArray, EmptyArray) {
    dir.write("sub/p.npy", npy_file(float_dict("<f8", 0, 4), ""));
    const auto d = load(R"({"type": "sphere_array", "npy": "p.npy"})");
    ASSERT_TRUE(d) << d.error();
    EXPECT_EQ(d->object_count, 0u);
}

TEST_F(SphereArray, ErrorsNameTheObjectTheKeyAndTheFile) {
    const std::string p = R"({"type": "sphere_array", "npy": "p.npy"})";
    dir.write("sub/p.npy", npy_matrix(kCentresRadii, 4));
    EXPECT_EQ(error(R"({"type": "sphere_array"})"), "DIR/sub/s.json: objects[0]: missing key \"npy\"");
    EXPECT_EQ(error(R"({"type": "sphere_array", "npy": 3})"), "DIR/sub/s.json: objects[0]: npy: expected a string");
    EXPECT_EQ(error(R"({"type": "sphere_array", "npy": "p.npy", "color": [1, 1, 1]})"),
              "DIR/sub/s.json: objects[0]: unknown key \"color\"");
    std::filesystem::create_directories(dir.path() / "sub" / "d.npy");
    EXPECT_EQ(error(R"({"type": "sphere_array", "npy": "d.npy"})"),
              "DIR/sub/s.json: objects[0]: npy: DIR/sub/d.npy: not a regular file");
    // A FIFO is refused without waiting for a writer.
    ASSERT_EQ(::mkfifo(dir.file("sub/f.npy").c_str(), 0600), 0);
    EXPECT_EQ(error(R"({"type": "sphere_array", "npy": "f.npy"})"),
              "DIR/sub/s.json: objects[0]: npy: DIR/sub/f.npy: not a regular file");
    dir.write("sub/t.npy", "not npy");
    EXPECT_EQ(error(R"({"type": "sphere_array", "npy": "t.npy"})"),
              "DIR/sub/s.json: objects[0]: npy: DIR/sub/t.npy: not a .npy file (no \\x93NUMPY magic)");
    dir.write("sub/p3.npy", npy_matrix({1, 2, 3}, 3));
    EXPECT_EQ(error(R"({"type": "sphere_array", "npy": "p3.npy"})"),
              "DIR/sub/s.json: objects[0]: npy: DIR/sub/p3.npy: npy header: shape (1, 3): expected (N, 4)");
    dir.write("sub/i.npy", npy_file("{'descr': '<i4', 'fortran_order': False, 'shape': (1, 4), }", std::string(16, '\0')));
    EXPECT_EQ(error(R"({"type": "sphere_array", "npy": "i.npy"})"),
              "DIR/sub/s.json: objects[0]: npy: DIR/sub/i.npy: npy header: descr '<i4': expected '<f4' or '<f8' "
              "(little-endian float32 or float64)");
    dir.write("sub/short.npy", npy_file(float_dict("<f8", 4, 4), npy_floats(kCentresRadii, false)));
    EXPECT_EQ(error(R"({"type": "sphere_array", "npy": "short.npy"})"),
              "DIR/sub/s.json: objects[0]: npy: DIR/sub/short.npy: truncated data: shape (4, 4) of '<f8' needs 128 bytes");
    dir.write("sub/long.npy", npy_matrix(kCentresRadii, 4) + "x");
    EXPECT_EQ(error(R"({"type": "sphere_array", "npy": "long.npy"})"),
              "DIR/sub/s.json: objects[0]: npy: DIR/sub/long.npy: bytes after the data of shape (3, 4)");
    dir.write("sub/c2.npy", npy_matrix({1, 1, 1, 1, 1, 1}, 3));
    EXPECT_EQ(error(R"({"type": "sphere_array", "npy": "p.npy", "colors_npy": "c2.npy"})"),
              "DIR/sub/s.json: objects[0]: colors_npy: 2 rows for 3 spheres (one row per sphere)");
    dir.write("sub/c4.npy", npy_matrix(kCentresRadii, 4));
    EXPECT_EQ(error(R"({"type": "sphere_array", "npy": "p.npy", "colors_npy": "c4.npy"})"),
              "DIR/sub/s.json: objects[0]: colors_npy: DIR/sub/c4.npy: npy header: shape (3, 4): expected (N, 3)");
    // The objects before it are fine; its index is its place in "objects".
    EXPECT_EQ(error(p + ", " + R"({"type": "sphere_array", "npy": "nope.npy"})"),
              "DIR/sub/s.json: objects[1]: npy: DIR/sub/nope.npy: cannot open: No such file or directory");
}

TEST_F(SphereArray, BuildErrorsNameTheSpheresId) {
    dir.write("sub/p.npy", npy_matrix({0, 0, 0, 1, 0, 0, 0, -1}, 4));
    const auto d = load(R"({"type": "sphere", "center": [9, 9, 9], "radius": 1, "color": [1, 0, 0]}, )"
                        R"({"type": "sphere_array", "npy": "p.npy"})");
    ASSERT_TRUE(d) << d.error();
    const auto scene = build_scene(*d);
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().rfind(dir.file("sub/s.json") + ": object 2 (sphere): radius", 0), 0u) << scene.error();
}

TEST_F(SphereArray, CountsTowardTheObjectLimit) {
    dir.write("sub/p.npy", npy_matrix(kCentresRadii, 4));
    const std::string sphere = R"({"type": "sphere", "center": [9, 9, 9], "radius": 1, "color": [1, 0, 0]})";
    const std::string array = R"({"type": "sphere_array", "npy": "p.npy"})";
    EXPECT_EQ(error(sphere + ", " + array, {.max_objects = 4}), "");
    EXPECT_EQ(error(sphere + ", " + array, {.max_objects = 3}), "DIR/sub/s.json: objects: more than the limit of 3 objects");
    EXPECT_EQ(error(array + ", " + sphere, {.max_objects = 3}), "DIR/sub/s.json: objects: more than the limit of 3 objects");
    EXPECT_EQ(error(array + ", " + array, {.max_objects = 5}), "DIR/sub/s.json: objects: more than the limit of 5 objects");
}

}  // namespace
