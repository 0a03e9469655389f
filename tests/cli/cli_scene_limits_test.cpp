// The tool's scene limits and NUL rule (docs/design.md §17): one line, exit status 2, outputs
// untouched; --max-scene-bytes and --max-scene-objects raise the limits; an endless standard
// input ends in an error, not in growing memory.
#include "cli_run.hpp"
#include "sanitized.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::read_file;
using lanecast::testing::RunResult;

const std::string kLimitsSphere = R"({"type": "sphere", "center": [0, 0, 100], "radius": 1, "color": [1, 1, 1]})";
const std::string kTwoSpheres = "{\"objects\": [" + kLimitsSphere + ", " + kLimitsSphere + "]}";

class CliSceneLimits : public CliTest {
protected:
    void SetUp() override {
        dir.write("rays.csv", "0,0,0,0,0,1\n");
        dir.write("hits.csv", "old hits");
    }
    /// Casts with `args` (the scene options); the answers file is hits.csv.
    RunResult cast(const std::string& args, const std::string& prefix = "") const {
        return run("cast --rays rays.csv -o hits.csv " + args, prefix);
    }
    /// Exit status 2 and exactly `line` on stderr, hits.csv untouched.
    void expect_refused(const RunResult& r, const std::string& line) const {
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.err, "lanecast: " + line + "\n");
        EXPECT_EQ(read_file(dir.file("hits.csv")), "old hits");
    }
    /// Exit status 0 and the answer in hits.csv, which is then reset.
    void expect_cast(const RunResult& r) const {
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(read_file(dir.file("hits.csv")), "0,99\n");
        dir.write("hits.csv", "old hits");
    }
};

TEST_F(CliSceneLimits, NulAfterAValidScene) {
    dir.write("nul.json", kTwoSpheres + std::string(1, '\0') + "garbage");
    expect_refused(cast("--scene nul.json"), "nul.json: NUL byte at offset " + std::to_string(kTwoSpheres.size()));
    dir.write("mid.json", "{\"objects\": [" + std::string(1, '\0') + "]}");
    expect_refused(cast("--scene - < mid.json"), "<stdin>: NUL byte at offset 13");
}

TEST_F(CliSceneLimits, EndlessStandardInputIsRefused) {
    // The NUL in the first block read ends it (this read grew past 1.9 GB before).
    expect_refused(cast("--scene - < /dev/zero"), "<stdin>: NUL byte at offset 0");
}

TEST_F(CliSceneLimits, EndlessStandardInputWithoutNulStopsAtTheLimit) {
    if (lctest::kSanitized) GTEST_SKIP() << "sanitizer runtimes reserve more address space than the limit";
    // Under an address-space limit: a reader that went on would fail with bad_alloc, not hang the machine.
    expect_refused(cast("--scene - --max-scene-bytes 1MiB", "yes '[' | prlimit --as=800000000"),
                   "<stdin>: larger than the limit of 1048576 bytes");
}

TEST_F(CliSceneLimits, MaxSceneBytesRaisesTheLimit) {
    dir.write("two.json", kTwoSpheres);
    const std::string size = std::to_string(kTwoSpheres.size());
    expect_refused(cast("--scene two.json --max-scene-bytes " + std::to_string(kTwoSpheres.size() - 1)),
                   "two.json: larger than the limit of " + std::to_string(kTwoSpheres.size() - 1) + " bytes");
    expect_cast(cast("--scene two.json --max-scene-bytes " + size));
    expect_cast(cast("--scene - --max-scene-bytes " + size + " < two.json"));
    // CLI11's size units: kb = 1000, kib = 1024.
    dir.write("padded.json", kTwoSpheres + std::string(2000, ' '));
    expect_refused(cast("--scene padded.json --max-scene-bytes 2kb"), "padded.json: larger than the limit of 2000 bytes");
    expect_refused(cast("--scene padded.json --max-scene-bytes 2KiB"), "padded.json: larger than the limit of 2048 bytes");
    expect_cast(cast("--scene padded.json --max-scene-bytes 3kib"));
    const auto bad = cast("--scene two.json --max-scene-bytes lots");
    EXPECT_EQ(bad.status, 2);
    EXPECT_EQ(bad.err.rfind("lanecast: --max-scene-bytes: lots unit not recognized.", 0), 0u) << bad.err;
}

TEST_F(CliSceneLimits, MaxSceneObjectsRaisesTheLimit) {
    dir.write("two.json", kTwoSpheres);
    expect_refused(cast("--scene two.json --max-scene-objects 1"), "two.json: objects: more than the limit of 1 objects");
    expect_cast(cast("--scene two.json --max-scene-objects 2"));
    const auto r = run("render --scene two.json --max-scene-objects 1 -o out.png");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "lanecast: two.json: objects: more than the limit of 1 objects\n");
}

TEST_F(CliSceneLimits, DefaultsInTheHelp) {
    const auto r = run("cast --help");
    EXPECT_NE(r.out.find("--max-scene-bytes"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("=1073741824"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--max-scene-objects UINT=10000000"), std::string::npos) << r.out;
}

}  // namespace
