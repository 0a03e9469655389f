// Threads that cannot be created (docs/design.md §17): under RLIMIT_NPROC, as an unprivileged
// user (root is exempt), an explicit --threads N is exit status 2 with one line and nothing
// written, and all cores (--threads 0) falls back to the threads that can be started, with the
// same answers. Out-of-range counts are refused the same way by render and cast.
#include "cli_run.hpp"

#include <gtest/gtest.h>

#include <pthread.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::read_file;
using Names = std::vector<std::string>;

/// How the tool is run under RLIMIT_NPROC = 1: as "nobody" when we are root.
std::string nproc_prefix() {
    return std::string(::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "") + "prlimit --nproc=1";
}

extern "C" void* nothing(void*) { return nullptr; }

/// Why RLIMIT_NPROC cannot refuse a thread here, or "" when it can: a child takes the user the
/// tool will run as and the limit, then tries to start one thread.
std::string nproc_not_enforced() {
    if (::access("/usr/bin/setpriv", X_OK) != 0 && ::geteuid() == 0) return "setpriv(1) is missing: cannot run as nobody";
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(3);
        const rlimit one{1, 1};
        if (::setrlimit(RLIMIT_NPROC, &one) != 0) ::_exit(4);
        pthread_t id;
        ::_exit(::pthread_create(&id, nullptr, nothing, nullptr) != 0 ? 0 : 1);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!WIFEXITED(status)) return "the probe child did not exit";
    switch (WEXITSTATUS(status)) {
        case 0: return "";
        case 1: return "RLIMIT_NPROC is not enforced for this user here (CAP_SYS_RESOURCE or CAP_SYS_ADMIN?)";
        case 3: return "cannot switch to the user nobody (65534)";
        default: return "cannot set RLIMIT_NPROC";
    }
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
            const auto r = run(command + " --threads " + count);
            EXPECT_EQ(r.status, 2) << command;
            EXPECT_EQ(lines(r.err), Names{"lanecast: --threads: must be from 0 (all cores) to 1024, got " + count +
                                          " (see lanecast --help)"})
                << command;
        }
    EXPECT_EQ(dir.entries(), Names{"rays.csv"});
}

}  // namespace
