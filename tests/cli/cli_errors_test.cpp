// Bad input: one line "lanecast: ..." naming the file and line or object, exit status 2,
// no output file created and no existing output file touched.
#include "cli_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::read_file;
using lanecast::testing::RunResult;

const char* const kSphere = R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "color": [1, 1, 1]})";

class CliErrorTest : public CliTest {
protected:
    /// A pre-existing output that no failed run may replace.
    void SetUp() override {
        dir.write("out.png", "old png");
        dir.write("hits.csv", "old hits");
    }
    /// Status 2, exactly one line on stderr starting with `prefix`, nothing on stdout, and
    /// the directory holding exactly `files` with the old outputs intact.
    void expect_failure(const RunResult& r, const std::string& prefix, std::vector<std::string> files) const {
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err.rfind("lanecast: " + prefix, 0), 0u) << r.err;
        EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
        EXPECT_EQ(r.err.back(), '\n');
        files.push_back("hits.csv");
        files.push_back("out.png");
        std::sort(files.begin(), files.end());
        EXPECT_EQ(dir.entries(), files);
        EXPECT_EQ(read_file(dir.file("out.png")), "old png");
        EXPECT_EQ(read_file(dir.file("hits.csv")), "old hits");
    }
    RunResult render_file(const std::string& json) {
        dir.write("bad.json", json);
        return run("render --scene bad.json -o out.png --hits hits.csv");
    }
};

TEST_F(CliErrorTest, MissingSceneFile) {
    expect_failure(run("render --scene missing.json -o out.png"),
                   "missing.json: cannot open: No such file or directory\n", {});
}

TEST_F(CliErrorTest, UnknownBuiltinScene) {
    expect_failure(run("render --scene fig9 -o out.png"), "unknown scene \"fig9\" (not a file; built-in scenes: ", {});
}

TEST_F(CliErrorTest, BadJsonNamesTheLine) {
    expect_failure(render_file("{\n  \"objects\": [\n    {\"type\": \"sphere\",, }\n  ]\n}\n"),
                   "bad.json: line 3, column 23: syntax error", {"bad.json"});
}

TEST_F(CliErrorTest, UnknownKey) {
    expect_failure(render_file(R"({"view_plane": {"hress": 10}, "objects": []})"),
                   "bad.json: view_plane: unknown key \"hress\"\n", {"bad.json"});
}

TEST_F(CliErrorTest, WrongTypeNamesTheObject) {
    expect_failure(render_file(std::string(R"({"objects": [)") + kSphere +
                               R"(, {"type": "sphere", "center": [0, 0, 0], "radius": "big", "color": [1, 1, 1]}]})"),
                   "bad.json: objects[1]: radius: expected a number\n", {"bad.json"});
}

TEST_F(CliErrorTest, NegativeRadiusNamesTheObject) {
    expect_failure(render_file(std::string(R"({"objects": [)") + kSphere +
                               R"(, {"type": "sphere", "center": [0, 0, 0], "radius": -2, "color": [1, 1, 1]}]})"),
                   "bad.json: object 1 (sphere): radius", {"bad.json"});
}

TEST_F(CliErrorTest, ZeroNormalNamesTheObject) {
    expect_failure(render_file(R"({"objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 0], "color": [1, 1, 1]}]})"),
                   "bad.json: object 0 (plane): normal", {"bad.json"});
}

TEST_F(CliErrorTest, BadCsvNumberNamesLineAndField) {
    dir.write("rays.csv", "0,0,100,0,0,-1\n# comment\n0,abc,100,0,0,-1\n");
    expect_failure(run("cast --scene fig3-18-red-sphere --rays rays.csv -o hits.csv"),
                   "rays.csv: line 3: field 2: not a number: \"abc\"\n", {"rays.csv"});
}

TEST_F(CliErrorTest, WrongCsvFieldCount) {
    dir.write("rays.csv", "\n0,0,100,0,0\n");
    expect_failure(run("cast --scene fig3-18-red-sphere --rays rays.csv -o hits.csv"),
                   "rays.csv: line 2: expected 6 or 8 comma-separated numbers, got 5\n", {"rays.csv"});
    // The first ray line fixes the columns for the whole file.
    dir.write("rays.csv", "# x\n0,0,100,0,0,-1\n\n0,0,100,0,0,-1,0,1\n");
    expect_failure(run("cast --scene fig3-18-red-sphere --rays rays.csv -o hits.csv"),
                   "rays.csv: line 4: expected 6 comma-separated numbers, got 8 (as the first ray line)\n", {"rays.csv"});
}

TEST_F(CliErrorTest, MissingRaysFile) {
    expect_failure(run("cast --scene fig3-18-red-sphere --rays none.csv -o hits.csv"),
                   "none.csv: cannot open: No such file or directory\n", {});
}

TEST_F(CliErrorTest, BadPrecisionValue) {
    expect_failure(run("render --precision quad -o out.png"), "--precision: quad not in {float,double}", {});
    dir.write("rays.csv", "0,0,100,0,0,-1\n");
    expect_failure(run("cast --scene fig3-18-red-sphere --rays rays.csv --precision half -o hits.csv"),
                   "--precision: half not in {float,double}", {"rays.csv"});
}

TEST_F(CliErrorTest, BadOptionValues) {
    expect_failure(run("render --tracer shaded -o out.png"), "--tracer: shaded not in", {});
    expect_failure(run("render --quadratic cubic -o out.png"), "--quadratic: cubic not in", {});
    expect_failure(run("render --threads -1 -o out.png"), "--threads: ", {});
    expect_failure(run("render --hres 0 -o out.png"), "--hres: Value 0 not in range 1 to 1000000", {});
    expect_failure(run("render --hres 2.5 -o out.png"), "--hres: Value 2.5 not in range 1 to 1000000", {});
    expect_failure(run("render --pixel-size -1 -o out.png"), "--pixel-size: Value -1 is not a finite number > 0", {});
    expect_failure(run("render --pixel-size nan -o out.png"), "--pixel-size: Value nan is not a finite number > 0", {});
}

TEST_F(CliErrorTest, CommandLineErrors) {
    expect_failure(run(""), "A subcommand is required", {});
    expect_failure(run("paint"), "unknown subcommand \"paint\" (expected render, cast or scenes)\n", {});
    expect_failure(run("render --frobnicate -o out.png"), "", {});
    expect_failure(run("cast --scene fig3-18-red-sphere -o hits.csv"), "--rays is required", {});
}

TEST_F(CliErrorTest, UnwritableOutputDirectory) {
    expect_failure(run("render --scene fig3-18-red-sphere -o nodir/x.png"),
                   "nodir/x.png: cannot create file: No such file or directory\n", {});
    // The PNG's directory is fine but the hits file's is not: neither file is written.
    expect_failure(run("render --scene fig3-18-red-sphere -o new.png --hits nodir/h.csv"),
                   "nodir/h.csv: cannot create file: No such file or directory\n", {});
    dir.write("rays.csv", "0,0,100,0,0,-1\n");
    expect_failure(run("cast --scene fig3-18-red-sphere --rays rays.csv -o nodir/h.csv"),
                   "nodir/h.csv: cannot create file: No such file or directory\n", {"rays.csv"});
    // An existing directory as the output: the rename fails, nothing is left behind.
    std::filesystem::create_directories(dir.path() / "sub" / "inner");
    expect_failure(run("render --scene fig3-18-red-sphere -o sub"), "sub: cannot write file: ", {"rays.csv", "sub"});
}

TEST_F(CliErrorTest, TooManyPixelsNamesTheOptionsOrTheFile) {
    expect_failure(run("render --hres 100000 --vres 100000 -o out.png"),
                   "--hres/--vres: 100000x100000 = 1e+10 pixels, more than the 2^28 a render allows\n", {});
    expect_failure(run("render --hres 20000 -o out.png --scene big.json"), "big.json: cannot open", {});
    dir.write("big.json", R"({"view_plane": {"hres": 20000, "vres": 20000}, "objects": []})");
    expect_failure(run("render --scene big.json -o out.png"),
                   "big.json: view_plane: 20000x20000 = 4e+08 pixels, more than the 2^28 a render allows\n", {"big.json"});
    expect_failure(run("render --scene big.json --vres 14000 -o out.png"),
                   "--vres: 20000x14000 = 2.8e+08 pixels, more than the 2^28 a render allows\n", {"big.json"});
}

TEST_F(CliErrorTest, KernelViewErrorsNameTheBuiltinAndTheOption) {
    expect_failure(run("render --pixel-size 1e38 -o out.png"),
                   "--pixel-size (with built-in scene chapter3-opener): view_plane: pixel origins beyond float's range", {});
    dir.write("far.json", R"({"view_plane": {"zw": 1e39}, "objects": []})");
    expect_failure(run("render --scene far.json -o out.png"), "far.json: view_plane: pixel origins beyond float's range",
                   {"far.json"});
}

TEST_F(CliErrorTest, OnlyOneStandardStream) {
    expect_failure(run("cast --scene - --rays - -o hits.csv"),
                   "--scene - and --rays -: only one input can be standard input\n", {});
    expect_failure(run("render --scene fig3-18-red-sphere -o - --hits -"),
                   "-o - and --hits -: only one output can be standard output\n", {});
}

TEST_F(CliErrorTest, BadCastOptionValues) {
    dir.write("rays.csv", "0,0,100,0,0,-1\n");
    const std::string cast = "cast --scene fig3-18-red-sphere --rays rays.csv -o hits.csv ";
    expect_failure(run(cast + "--format tsv"), "--format: tsv not in {csv,npy}", {"rays.csv"});
    expect_failure(run(cast + "--query any"), "--query: any not in {nearest,occluded}", {"rays.csv"});
    expect_failure(run(cast + "--threads -2"), "--threads: ", {"rays.csv"});
    expect_failure(run(cast + "--format npy"), "rays.csv: not a .npy file (no \\x93NUMPY magic)\n", {"rays.csv"});
    expect_failure(run("render --repeat 0 -o out.png"), "--repeat: Value 0 not in range", {"rays.csv"});
}

TEST_F(CliErrorTest, HelpIsNotAnError) {
    const auto r = run("render --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("--precision"), std::string::npos);
}

}  // namespace
