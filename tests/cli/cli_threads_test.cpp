// Threads that cannot be created (docs/design.md §17): under RLIMIT_NPROC, as an unprivileged
// user (root is exempt), an explicit --threads N is exit status 2 with one line and nothing
// written, and all cores (--threads 0) falls back to the threads that can be started, with the
// same answers. Out-of-range counts are refused the same way by render and cast.
#include "cli_run.hpp"
#include "nproc_limit.hpp"
#include "sanitized.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include <sys/stat.h>
#include <unistd.h>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::read_file;
using Names = std::vector<std::string>;

/// How the tool is run under RLIMIT_NPROC = 1: as "nobody" when we are root. Under a sanitizer
/// without leak checking: LeakSanitizer starts a thread at exit, which the limit refuses.
std::string nproc_prefix() {
    const char* asan = std::getenv("ASAN_OPTIONS");
    const std::string env = lctest::kSanitized
        ? "env ASAN_OPTIONS=" + std::string(asan != nullptr && *asan != 0 ? std::string(asan) + ":" : "") + "detect_leaks=0 "
        : "";
    return std::string(::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "") + env + "prlimit --nproc=1";
}

/// Why RLIMIT_NPROC cannot refuse a thread to the tool here, or "" when it can.
std::string nproc_not_enforced() {
    if (::geteuid() == 0 && ::access("/usr/bin/setpriv", X_OK) != 0) return "setpriv(1) is missing: cannot run as nobody";
    // A clone in a directory only root may enter (mktemp -d makes it 0700) hides the tool from nobody.
    if (::geteuid() == 0 &&
        std::system(("setpriv --reuid=65534 --regid=65534 --clear-groups test -x '" + std::string(LANECAST_EXE) + "'").c_str()) != 0)
        return "nobody cannot reach " + std::string(LANECAST_EXE) + " (a parent directory is closed to others)";
    return lctest::under_nproc_limit([] { return std::string(); });
}

class CliThreads : public CliTest {
protected:
    void SetUp() override {
        if (const std::string why = nproc_not_enforced(); !why.empty()) GTEST_SKIP() << why;
        ::chmod(dir.path().c_str(), 0777);  // "nobody" writes the outputs
    }
};

TEST_F(CliThreads, RenderThreadsThatCannotStartAreAnError) {
    keep("out.png", "old picture");
    const auto r = run("render --threads 2 -o out.png", nproc_prefix());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(lines(r.err), Names{"lanecast: --threads 2: render: cannot start 2 threads (1 could be started): "
                                  "Resource temporarily unavailable"});
    expect_kept();
}

TEST_F(CliThreads, RenderOnAllCoresFallsBackToTheThreadsThatStart) {
    ASSERT_EQ(run("render --hres 300 --vres 300 -o ref.png --hits ref.csv").status, 0);
    const auto r = run("render --hres 300 --vres 300 --threads 0 -o out.png --hits hits.csv", nproc_prefix());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(dir.entries(), (Names{"hits.csv", "out.png", "ref.csv", "ref.png"}));
    EXPECT_TRUE(read_file(dir.file("hits.csv")) == read_file(dir.file("ref.csv"))) << "other hits on fewer threads";
    EXPECT_TRUE(read_file(dir.file("out.png")) == read_file(dir.file("ref.png"))) << "another image on fewer threads";
}

TEST_F(CliThreads, CastThreadsThatCannotStartAreAnError) {
    dir.write("rays.csv", "0,0,200,0,0,-1\n");
    keep("hits.csv", "old hits");
    const auto r = run("cast --scene fig3-18-red-sphere --rays rays.csv --threads 2 -o hits.csv", nproc_prefix());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(lines(r.err), Names{"lanecast: --threads 2: cast: cannot start 2 threads (1 could be started): "
                                  "Resource temporarily unavailable"});
    expect_kept({"rays.csv"});
}

TEST_F(CliThreads, CastOnAllCoresFallsBackToTheThreadsThatStart) {
    std::string rays;
    for (int i = 0; i < 5000; ++i) rays += std::to_string(i % 200 - 100) + ",0,200,0,0,-1\n";
    dir.write("rays.csv", rays);
    ASSERT_EQ(run("cast --scene fig3-18-red-sphere --rays rays.csv -o ref.csv").status, 0);
    const auto r = run("cast --scene fig3-18-red-sphere --rays rays.csv --threads 0 -o hits.csv", nproc_prefix());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(read_file(dir.file("hits.csv")) == read_file(dir.file("ref.csv"))) << "other hits on fewer threads";
}

TEST_F(CliTest, ThreadCountsBeyondTheMaximumAreRefusedAlike) {
    dir.write("rays.csv", "0,0,200,0,0,-1\n");
    for (const std::string command : {"render -o out.png", "cast --scene fig3-18-red-sphere --rays rays.csv"})
        for (const std::string count : {"1025", "-1"}) {
            // 1 GB: a count let through by mistake cannot start its threads (no limit under ASan).
            const auto r = run(command + " --threads " + count, lctest::kSanitized ? "" : "prlimit --as=1000000000");
            EXPECT_EQ(r.status, 2) << command;
            EXPECT_EQ(lines(r.err), Names{"lanecast: --threads: must be from 0 (all cores) to 1024, got " + count +
                                          " (see lanecast --help)"})
                << command;
        }
    EXPECT_EQ(dir.entries(), Names{"rays.csv"});
}

}  // namespace
