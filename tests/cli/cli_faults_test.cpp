// The tool under resource limits and output faults (docs/design.md §17), run as a user would:
// every failure is one line on stderr and exit status 2, earlier outputs survive unchanged and
// no temporary file is left.
#include "cli_run.hpp"
#include "fatal_signals.hpp"
#include "sanitized.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <regex>
#include <cstdlib>
#include <string>

#include <sys/stat.h>
#include <sys/wait.h>

namespace {

using lanecast::testing::fatal_signals;
using lanecast::testing::signal_name;
using lanecast::testing::untestable_signal;
using lanecast::testing::CliTest;
using lanecast::testing::read_file;
using Names = std::vector<std::string>;

// Under AddressSanitizer the tool reserves terabytes of shadow address space, so an
// address-space limit stops it before main; those cases run in the Release suite.
using lctest::kSanitized;

TEST_F(CliTest, FileSizeLimitOnPngFailsCleanly) {
    dir.write("out.png", "old picture");
    const auto r = run("render --hres 1500 --vres 1500 -o out.png", "prlimit --fsize=2000");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(lines(r.err), Names{"lanecast: out.png: Write Error: File too large"});
    EXPECT_EQ(dir.entries(), Names{"out.png"});
    EXPECT_TRUE(read_file(dir.file("out.png")) == "old picture") << "out.png was changed";
}

TEST_F(CliTest, FileSizeLimitOnHitsCsvFailsCleanly) {
    dir.write("out.png", "old picture");
    dir.write("hits.csv", "old hits");
    // The PNG of a plain 60x60 view fits in 2000 bytes, its 3600 hit lines do not.
    const auto r = run("render --scene fig3-18-red-sphere --hres 60 --vres 60 -o out.png --hits hits.csv",
                       "prlimit --fsize=2000");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
    EXPECT_EQ(dir.entries(), (Names{"hits.csv", "out.png"}));
    EXPECT_TRUE(read_file(dir.file("out.png")) == "old picture") << "out.png was changed";
    EXPECT_TRUE(read_file(dir.file("hits.csv")) == "old hits") << "hits.csv was changed";
}

TEST_F(CliTest, FullDeviceAsOutputIsAnError) {
    const auto r = run("render --hres 64 --vres 64 -o /dev/full");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find("/dev/full"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    struct stat st {};
    ASSERT_EQ(::stat("/dev/full", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(CliTest, ReadOnlyDirectoryIsRefusedBeforeRendering) {
    dir.write("out.png", "old picture");
    ASSERT_EQ(::chmod(dir.path().c_str(), 0555), 0);
    // As root, permission bits do not apply: run the tool as "nobody".
    const auto r = run("render -o out.png", ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups" : "");
    ::chmod(dir.path().c_str(), 0700);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(lines(r.err), Names{"lanecast: out.png: cannot create file: Permission denied"});
    EXPECT_EQ(dir.entries(), Names{"out.png"});
    EXPECT_TRUE(read_file(dir.file("out.png")) == "old picture") << "out.png was changed";
}

class CliSignal : public CliTest, public ::testing::WithParamInterface<int> {};

TEST_P(CliSignal, MidRenderLeavesThePreviousOutput) {
    if (const std::string why = untestable_signal(GetParam()); !why.empty()) GTEST_SKIP() << why;
    dir.write("out.png", "old picture");
    dir.write("hits.csv", "old hits");
    // The outputs' temporary files exist from the start; the signal lands during the render
    // (--repeat keeps it rendering: one 2000×2000 render can finish within the 0.3 s).
    // (timeout runs the tool in the foreground: a background job of sh would ignore SIGINT.
    // No core file: the signals that dump core would leave one in dir.)
    const auto r = run("render --hres 2000 --vres 2000 --repeat 1000 -o out.png --hits hits.csv",
                       "prlimit --core=0 timeout --preserve-status -s " + std::to_string(GetParam()) + " 0.3");
    EXPECT_EQ(r.status, 128 + GetParam()) << r.err;
    EXPECT_EQ(dir.entries(), (Names{"hits.csv", "out.png"}));
    EXPECT_TRUE(read_file(dir.file("out.png")) == "old picture") << "out.png was changed";
    EXPECT_TRUE(read_file(dir.file("hits.csv")) == "old hits") << "hits.csv was changed";
}

// Every catchable signal whose default action ends the process (signal(7)), sent by another
// process: SIGXFSZ too (only the kernel's own, for a file-size limit, makes a write fail instead).
INSTANTIATE_TEST_SUITE_P(Signals, CliSignal, ::testing::ValuesIn(fatal_signals()), signal_name);

TEST_F(CliTest, RenderBeyondTheAddressSpaceLimitIsRefusedUpFront) {
    if (kSanitized) GTEST_SKIP() << "sanitizer runtimes reserve more address space than the limit";
    dir.write("out.png", "old picture");
    const auto r = run("render --hres 12000 --vres 12000 --tracer depth -o out.png", "prlimit --as=800000000");
    EXPECT_EQ(r.status, 2) << r.err;
    const auto l = lines(r.err);
    ASSERT_EQ(l.size(), 1u) << r.err;
    EXPECT_TRUE(std::regex_search(l[0], std::regex("render 12000x12000 \\(depth tracer, float\\): needs [0-9.]+ MiB .* but "
                                                   "[0-9.]+ MiB is available \\(RLIMIT_AS\\)$"))) << l[0];
    EXPECT_EQ(dir.entries(), Names{"out.png"});
    EXPECT_TRUE(read_file(dir.file("out.png")) == "old picture") << "out.png was changed";
}

TEST_F(CliTest, RenderWithinTheAddressSpaceLimitRuns) {
    if (kSanitized) GTEST_SKIP() << "sanitizer runtimes reserve more address space than the limit";
    const auto r = run("render --hres 1500 --vres 1500 --tracer depth -o out.png", "prlimit --as=800000000");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(dir.entries(), Names{"out.png"});
}

TEST_F(CliTest, TooManyPixelsNamesTheRequest) {
    const auto r = run("render --hres 20000 --vres 20000 -o out.png");
    EXPECT_EQ(r.status, 2) << r.err;
    ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find("20000x20000"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("2^28"), std::string::npos) << r.err;
    EXPECT_TRUE(dir.entries().empty());
}

#ifdef LANECAST_REPORT_EXE
// The report's one output file (its figure is bench/plots.py's) is replaced atomically: a
// failed write leaves the earlier CSV as it was and no other file behind.
TEST_F(CliTest, ErrorReportUnderFileSizeLimitKeepsEarlierFiles) {
    dir.write("error_vs_time.csv", "old csv");
    const std::string command = "cd '" + dir.path().string() + "' && prlimit --fsize=600 '" LANECAST_REPORT_EXE
                                "' --repetitions 1 --out . >/dev/null 2>err.txt";
    const int raw = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) != 0) << "raw status " << raw;
    const std::string err = read_file(dir.file("err.txt"));
    EXPECT_NE(err.find("File too large"), std::string::npos) << err;
    EXPECT_EQ(dir.entries(), (Names{"err.txt", "error_vs_time.csv"}));
    EXPECT_TRUE(read_file(dir.file("error_vs_time.csv")) == "old csv") << "the CSV was changed";
}
#endif

}  // namespace
