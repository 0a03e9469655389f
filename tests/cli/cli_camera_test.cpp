// `render` through a pinhole camera: scene-file cameras, the --camera/--eye/... options and
// their precedence (command line, then file, then defaults), and every bad camera refused.
#include "cli_run.hpp"
#include "png_read.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::read_file;
using lanecast::testing::read_png;
using lanecast::testing::RunResult;

const char* const kRedSphere = R"({"type": "sphere", "center": [0, 0, 0], "radius": 85, "color": [1, 0, 0]})";

std::string scene_with_camera(const std::string& camera) {
    return std::string(R"({"view_plane": {"hres": 40, "vres": 30, "pixel_size": 1}, "objects": [)") + kRedSphere +
           R"(], "camera": )" + camera + "}";
}

TEST_F(CliTest, PinholeBuiltinsRender) {
    const auto r = run("render --scene chapter3-opener-pinhole --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto png = read_png(dir.file("chapter3-opener-pinhole.png"));
    ASSERT_TRUE(png.ok);
    EXPECT_EQ(png.width, 400);
    EXPECT_NE(png.pixel(200, 200), (std::vector<int>{0, 0, 0}));  // the cluster fills the middle
    EXPECT_EQ(png.pixel(2, 2), (std::vector<int>{0, 0, 0}));      // with a margin around it
    const auto big = run("render --scene random-100000-pinhole --hres 24 --vres 24 --quiet");
    ASSERT_EQ(big.status, 0) << big.err;
    EXPECT_TRUE(read_png(dir.file("random-100000-pinhole.png")).ok);
}

TEST_F(CliTest, PinholeDefaultsLookDownTheAxis) {
    // Default eye (0, 0, 500) towards the origin, distance 400: the four pixel rays leave the
    // axis at tan θ = √0.5 / 400 and hit at t = 500 cos θ − √(85² − (500 sin θ)²).
    const auto r = run("render --scene fig3-18-red-sphere --camera pinhole --precision double --hres 2 --vres 2 "
                       "--hits h.csv --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto hits = lines(read_file(dir.file("h.csv")));
    ASSERT_EQ(hits.size(), 4u);
    for (const auto& h : hits) {
        ASSERT_EQ(h.substr(0, 2), "0,") << h;
        const double theta = std::atan(std::sqrt(0.5) / 400);
        const double t = 500 * std::cos(theta) - std::sqrt(85.0 * 85.0 - std::pow(500 * std::sin(theta), 2));
        EXPECT_NEAR(std::stod(h.substr(2)), t, 1e-9) << h;
    }
}

TEST_F(CliTest, CommandLineCameraEqualsFileCamera) {
    dir.write("cam.json", scene_with_camera(
        R"({"type": "pinhole", "eye": [30, 40, 300], "look_at": [0, 0, 0], "up": [0, 1, 0.5], "distance": 150, "zoom": 2})"));
    dir.write("ortho.json", scene_with_camera(R"({"type": "orthographic"})"));
    ASSERT_EQ(run("render --scene cam.json --hits file.csv -o file.png --quiet").status, 0);
    const auto r = run("render --scene ortho.json --camera pinhole --eye 30,40,300 --look-at 0,0,0 --up 0,1,0.5 "
                       "--distance 150 --zoom 2 --hits cli.csv -o cli.png --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(read_file(dir.file("file.csv")) == read_file(dir.file("cli.csv")));
    EXPECT_TRUE(read_file(dir.file("file.png")) == read_file(dir.file("cli.png")));
    // Only --zoom given: the rest comes from the file.
    dir.write("zoom1.json", scene_with_camera(
        R"({"type": "pinhole", "eye": [30, 40, 300], "look_at": [0, 0, 0], "up": [0, 1, 0.5], "distance": 150})"));
    ASSERT_EQ(run("render --scene zoom1.json --zoom 2 --hits partial.csv -o p.png --quiet").status, 0);
    EXPECT_TRUE(read_file(dir.file("file.csv")) == read_file(dir.file("partial.csv")));
    // A pinhole option alone makes an orthographic file's camera a pinhole one.
    ASSERT_EQ(run("render --scene ortho.json --eye 30,40,300 --up 0,1,0.5 --distance 150 --zoom 2 --hits implied.csv "
                  "-o i.png --quiet").status, 0);
    EXPECT_TRUE(read_file(dir.file("file.csv")) == read_file(dir.file("implied.csv")));
    // --camera orthographic overrides the file's pinhole.
    ASSERT_EQ(run("render --scene ortho.json --hits o1.csv -o o1.png --quiet").status, 0);
    ASSERT_EQ(run("render --scene cam.json --camera orthographic --hits o2.csv -o o2.png --quiet").status, 0);
    EXPECT_TRUE(read_file(dir.file("o1.csv")) == read_file(dir.file("o2.csv")));
    EXPECT_FALSE(read_file(dir.file("o1.csv")) == read_file(dir.file("file.csv")));
}

class CliCameraErrorTest : public CliTest {
protected:
    void expect_refused(const std::string& options, const std::string& message) {
        dir.write("out.png", "old");
        const RunResult r = run("render --scene fig3-18-red-sphere -o out.png " + options);
        EXPECT_EQ(r.status, 2) << options;
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err.rfind("lanecast: " + message, 0), 0u) << options << ": " << r.err;
        EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
        EXPECT_EQ(read_file(dir.file("out.png")), "old");
        EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"});
    }
};

TEST_F(CliCameraErrorTest, BadCameraValues) {
    const std::string in = " (with built-in scene fig3-18-red-sphere): camera: ";
    expect_refused("--eye 1,2,3 --look-at 1,2,3", "--eye/--look-at" + in + "eye equals look_at\n");
    expect_refused("--eye 0,0,5 --up 0,0,-2", "--eye/--up" + in + "up is parallel to eye - look_at\n");
    expect_refused("--up 0,0,0 --camera pinhole", "--camera/--up" + in + "up must be non-zero\n");
    expect_refused("--distance 0", "--distance" + in + "distance must be finite and > 0\n");
    expect_refused("--distance -3", "--distance" + in + "distance must be finite and > 0\n");
    expect_refused("--distance nan", "--distance" + in + "distance must be finite and > 0\n");
    expect_refused("--zoom 0", "--zoom" + in + "zoom must be finite and > 0\n");
    expect_refused("--zoom -1", "--zoom" + in + "zoom must be finite and > 0\n");
    expect_refused("--eye nan,0,1", "--eye" + in + "eye must be finite\n");
    expect_refused("--look-at 0,inf,0", "--look-at" + in + "look_at must be finite\n");
    expect_refused("--eye 1,2", "--eye: expected X,Y,Z (three comma-separated numbers), got \"1,2\"");
    expect_refused("--eye 1,2,3,4", "--eye: expected X,Y,Z (three comma-separated numbers), got \"1,2,3,4\"");
    expect_refused("--up a,b,c", "--up: expected X,Y,Z");
    expect_refused("--distance far", "--distance: expected a number, got \"far\"");
    expect_refused("--zoom 2x", "--zoom: expected a number, got \"2x\"");
    expect_refused("--camera fisheye", "--camera: fisheye not in {orthographic,pinhole}");
    expect_refused("--camera orthographic --eye 0,0,9", "--eye: a pinhole option, but --camera orthographic\n");
}

TEST_F(CliCameraErrorTest, BadFileCameraNamesTheFile) {
    dir.write("out.png", "old");
    dir.write("bad.json", scene_with_camera(R"({"type": "pinhole", "eye": [0, 0, 9], "look_at": [0, 0, 9], "distance": 1})"));
    const RunResult r = run("render --scene bad.json -o out.png");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "lanecast: bad.json: camera: eye equals look_at\n");
    EXPECT_EQ(read_file(dir.file("out.png")), "old");
}

}  // namespace
