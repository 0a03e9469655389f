// Pipes both ways (`-` for --scene, --rays, -o, --hits), --repeat and --quiet (docs/design.md §15).
#include "cli_run.hpp"
#include "png_read.hpp"

#include <gtest/gtest.h>

#include <regex>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::read_file;
using lanecast::testing::read_png;

const char* const kPipeRays = "0,0,100,0,0,-1\n300,0,100,0,0,-1\n0,0,0,1,0,0\n";
const char* const kPipeHits = "0,15\n-1,inf\n0,85\n";

TEST_F(CliTest, CastRaysFromStdinToStdout) {
    dir.write("rays.csv", kPipeRays);
    const auto r = run("cast --scene fig3-18-red-sphere --rays - -o - < rays.csv");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, kPipeHits);
    EXPECT_EQ(r.err, "");
    // Real pipes on both sides: cat | lanecast | cat.
    const auto piped = run("scenes > /dev/null && cat rays.csv | '" LANECAST_EXE
                           "' cast --scene fig3-18-red-sphere --rays - | cat");
    ASSERT_EQ(piped.status, 0) << piped.err;
    EXPECT_EQ(piped.out, kPipeHits);
}

TEST_F(CliTest, CastSceneFromStdin) {
    dir.write("rays.csv", kPipeRays);
    dir.write("s.json", R"({"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 85, "color": [1, 0, 0]}]})");
    const auto r = run("cast --scene - --rays rays.csv < s.json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, kPipeHits);
}

TEST_F(CliTest, SceneFromStdinNamesStdinInErrors) {
    dir.write("s.json", R"({"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": -1, "color": [1, 0, 0]}]})");
    const auto r = run("render --scene - -o out.png < s.json");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("lanecast: <stdin>: object 0 (sphere): radius", 0), 0u) << r.err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"s.json"});
}

TEST_F(CliTest, RenderPngToStdoutEqualsFile) {
    const auto file = run("render --scene fig3-20-two-spheres-plane -o f.png --quiet");
    ASSERT_EQ(file.status, 0) << file.err;
    const auto piped = run("render --scene fig3-20-two-spheres-plane -o - --quiet");
    ASSERT_EQ(piped.status, 0) << piped.err;
    EXPECT_EQ(piped.err, "");
    EXPECT_TRUE(piped.out == read_file(dir.file("f.png")));
    // Without --quiet the summary goes to stderr, so the PNG stays clean.
    const auto loud = run("render --scene fig3-20-two-spheres-plane -o -");
    ASSERT_EQ(loud.status, 0);
    EXPECT_TRUE(loud.out == piped.out);
    EXPECT_NE(loud.err.find("-> <stdout>"), std::string::npos) << loud.err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"f.png"});
}

TEST_F(CliTest, RenderSceneFromStdinUsesItsName) {
    dir.write("s.json", R"({"name": "piped", "objects": []})");
    const auto r = run("render --scene - --quiet < s.json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"piped.png", "s.json"}));
    dir.write("t.json", R"({"objects": []})");
    ASSERT_EQ(run("render --scene - --quiet < t.json").status, 0);
    EXPECT_TRUE(read_png(dir.file("stdin.png")).ok);
}

TEST_F(CliTest, RenderHitsToStdout) {
    const auto r = run("render --scene fig3-18-red-sphere --hres 4 --vres 3 -o p.png --hits - --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(lines(r.out).size(), 12u);
    EXPECT_TRUE(read_png(dir.file("p.png")).ok);
}

TEST_F(CliTest, RenderOnceByDefaultBestOfRepeat) {
    const auto once = run("render --scene fig3-18-red-sphere");
    ASSERT_EQ(once.status, 0) << once.err;
    EXPECT_TRUE(std::regex_search(once.out, std::regex(" ms \\(1 render\\), "))) << once.out;
    const auto many = run("render --scene fig3-18-red-sphere --repeat 3");
    ASSERT_EQ(many.status, 0) << many.err;
    EXPECT_TRUE(std::regex_search(many.out, std::regex(" ms \\(best of 3 renders\\), "))) << many.out;
    EXPECT_TRUE(read_file(dir.file("fig3-18-red-sphere.png")).size() > 0);
}

TEST_F(CliTest, QuietPrintsNothing) {
    const auto r = run("render --scene fig3-18-red-sphere --quiet --repeat 2");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(read_png(dir.file("fig3-18-red-sphere.png")).ok);
}

}  // namespace
