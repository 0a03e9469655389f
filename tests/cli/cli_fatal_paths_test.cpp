// The tool's fatal paths (docs/design.md §17): a broken pipe on either output, a CPU-time limit,
// memory exhausted while a scene or a rays line is read. Each ends as it must (by the signal's
// own status, or exit status 2 and one line naming what was being read) with the earlier outputs
// untouched and no temporary file left. Every exhaustion runs under a prlimit.
#include "cli_run.hpp"
#include "sanitized.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <regex>
#include <string>

namespace {

using lanecast::testing::CliTest;
using Names = std::vector<std::string>;
// Under AddressSanitizer the tool reserves terabytes of shadow address space, so an
// address-space limit stops it before main; those cases run in the Release suite.
using lctest::kSanitized;

TEST_F(CliTest, BrokenPipeOnTheHitsLeavesThePngAsItWas) {
    keep("x.png", "old picture");
    // 10^6 hit lines (8 MB) outgrow any pipe buffer: the reader leaves after the first.
    const auto r = run_piped("render --hres 1000 --vres 1000 -o x.png --hits -", "head -1");
    EXPECT_EQ(r.status, 128 + SIGPIPE) << r.err;
    EXPECT_EQ(r.out, "-1,inf\n");
    expect_kept();
}

TEST_F(CliTest, BrokenPipeOnThePngLeavesTheHitsAsTheyWere) {
    keep("hits.csv", "old hits");
    // A 2000×2000 normal-tracer PNG of 10^5 spheres is about 4 MB, more than any pipe buffer.
    const auto r = run_piped("render --scene random-100000 --tracer normal --hres 2000 --vres 2000 -o - --hits hits.csv",
                             "head -c 8");
    EXPECT_EQ(r.status, 128 + SIGPIPE) << r.err;
    EXPECT_EQ(r.out, "\x89PNG\r\n\x1a\n");
    expect_kept();
}

TEST_F(CliTest, CpuTimeLimitEndsBySigxcpuAndLeavesThePreviousOutput) {
    keep("out.png", "old picture");
    keep("hits.csv", "old hits");
    // SIGXCPU at 1 s of CPU time (the soft limit); the hard limit's SIGKILL would come at 60 s.
    const auto r = run("render --hres 2000 --vres 2000 --repeat 1000000 -o out.png --hits hits.csv",
                       "prlimit --core=0 --cpu=1:60");
    EXPECT_EQ(r.status, 128 + SIGXCPU) << r.err;
    expect_kept();
}

TEST_F(CliTest, SceneParseBeyondTheAddressSpaceLimitNamesTheScene) {
    if (kSanitized) GTEST_SKIP() << "sanitizer runtimes reserve more address space than the limit";
    keep("out.png", "old picture");
    {
        std::ofstream scene(dir.file("big.json"));
        scene << "{\"objects\": [";
        for (int i = 0; i < 200000; ++i)
            scene << (i ? "," : "") << "{\"type\": \"sphere\", \"center\": [" << i << ", 0, 0], \"radius\": 1, \"color\": [1, 0, 0]}";
        scene << "]}";
    }
    // 24 MB: the tool starts, the 14 MB scene and its objects do not fit.
    const auto r = run("render --scene big.json --threads 1 -o out.png", "prlimit --as=24000000");
    EXPECT_EQ(r.status, 2) << r.err;
    const auto l = lines(r.err);
    ASSERT_EQ(l.size(), 1u) << r.err;
    EXPECT_TRUE(std::regex_match(l[0], std::regex("lanecast: big\\.json: (scene: )?out of memory .*"))) << l[0];
    expect_kept({"big.json"});
}

TEST_F(CliTest, LongRaysLineBeyondTheAddressSpaceLimitNamesTheLine) {
    if (kSanitized) GTEST_SKIP() << "sanitizer runtimes reserve more address space than the limit";
    keep("hits.csv", "old hits");
    dir.write("rays.csv", "0,0,200,0,0,-1\n" + std::string(std::size_t(48) << 20, '1') + "\n");
    // 100 MB: the reader's buffer cannot double past 32 MiB (64 MiB, the cap of a line, is refused
    // as too long, not as out of memory).
    const auto r = run("cast --scene fig3-18-red-sphere --rays rays.csv -o hits.csv", "prlimit --as=100000000");
    EXPECT_EQ(r.status, 2) << r.err;
    const auto l = lines(r.err);
    ASSERT_EQ(l.size(), 1u) << r.err;
    EXPECT_TRUE(std::regex_match(l[0], std::regex("lanecast: rays\\.csv: line 2: out of memory reading a line \\([0-9.]+ MiB read\\)")))
        << l[0];
    expect_kept({"rays.csv"});
}

}  // namespace
