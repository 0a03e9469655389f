// A scene file with a sphere array through the tool: the arrays are found next to the scene
// file whatever the working directory, and a bad array is one line with exit status 2.
#include "cli_run.hpp"
#include "npy_bytes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::npy_file;
using lanecast::testing::npy_floats;
using lanecast::testing::read_file;

TEST_F(CliTest, SphereArrayFromTheScenesDirectory) {
    std::filesystem::create_directories(dir.path() / "data");
    // Sphere 1 of the array is the one the ray meets first: ids continue from the JSON sphere.
    dir.write("data/p.npy", npy_file("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 4), }",
                                     npy_floats({0, 0, 200, 1, 0, 0, 50, 2}, true)));
    dir.write("data/s.json", R"({"objects": [{"type": "sphere", "center": [0, 0, 400], "radius": 1, "color": [1, 1, 1]},
                                              {"type": "sphere_array", "npy": "p.npy"}]})");
    dir.write("rays.csv", "0,0,0,0,0,1\n");
    const auto r = run("cast --scene data/s.json --rays rays.csv -o hits.csv");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read_file(dir.file("hits.csv")), "2,48\n");
    dir.write("data/p.npy", npy_file("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 4), }", npy_floats({0, 0}, true)));
    const auto bad = run("cast --scene data/s.json --rays rays.csv -o hits.csv");
    EXPECT_EQ(bad.status, 2);
    EXPECT_EQ(bad.err, "lanecast: data/s.json: objects[1]: npy: data/p.npy: truncated data: shape (2, 4) of '<f4' needs 32 bytes\n");
    EXPECT_EQ(read_file(dir.file("hits.csv")), "2,48\n");
}

}  // namespace
