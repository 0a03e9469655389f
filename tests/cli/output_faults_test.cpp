// Output faults (docs/design.md §17): a write that fails — file-size limit, read-only directory,
// full device or file system, a signal mid-write — leaves the previous file intact and no
// temporary file behind. Each case runs in a forked child where it changes process state
// (limits, user, signals), so the test process itself is unaffected.
#include <lanecast/scenefile/atomic_file.hpp>

#include "fatal_signals.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using lanecast::testing::fatal_signals;
using lanecast::testing::signal_name;
using lanecast::testing::untestable_signal;
using lanecast::scenefile::AtomicFile;
using lanecast::scenefile::write_file_atomic;
using lanecast::testing::read_file;
using lanecast::testing::TempDir;

/// Runs `body` in a child process and returns its raw wait status. The child exits 0 when
/// body returns true, 1 when it returns false.
int in_child(const std::function<bool()>& body) {
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(body() ? 0 : 1);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
}

bool exited_ok(int status) { return WIFEXITED(status) && WEXITSTATUS(status) == 0; }

/// Writes `bytes` bytes to `path` atomically; true iff it failed with a message naming the path
/// and containing `why` (the child's stderr shows the message either way).
bool fails_with(const std::string& path, std::size_t bytes, const std::string& why) {
    const auto err = write_file_atomic(path, std::string(bytes, 'x'));
    if (err) std::fprintf(stderr, "message: %s\n", err->c_str());
    return err && err->rfind(path + ": ", 0) == 0 && err->find(why) != std::string::npos;
}

/// An AtomicFile for `path` holding half of a new file, flushed to its temporary file.
lanecast::Expected<AtomicFile> half_written(const std::string& path) {
    auto file = AtomicFile::create(path);
    if (file) std::fputs("half of a new file", file->stream()), std::fflush(file->stream());
    return file;
}

class SignalMidWrite : public ::testing::TestWithParam<int> {};

TEST_P(SignalMidWrite, RemovesTheTemporaryAndEndsByThatSignal) {
    const int sig = GetParam();
    if (const std::string why = untestable_signal(sig); !why.empty()) GTEST_SKIP() << why;
    TempDir dir;
    const std::string path = dir.write("out.png", "old");
    const int status = in_child([&] {
        if (!half_written(path)) return false;
        ::raise(sig);
        return false;  // not reached: the signal ends the process
    });
    ASSERT_TRUE(WIFSIGNALED(status)) << "wait status " << status;
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"});
    EXPECT_EQ(read_file(path), "old");
}

// Every catchable signal whose default action ends the process (signal(7)). raise() sends
// SIGXFSZ as a user would (SI_TKILL): only the kernel's, for a file-size limit, is let through.
INSTANTIATE_TEST_SUITE_P(Signals, SignalMidWrite, ::testing::ValuesIn(fatal_signals()), signal_name);

TEST(OutputFaults, ExitMidWriteRemovesTheTemporary) {
    TempDir dir;
    const std::string path = dir.write("out.png", "old");
    const int status = in_child([&] {
        auto file = half_written(path);
        if (!file) return false;
        std::exit(3);  // as a library's fatal error does (libgomp's): no destructor runs
    });
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 3) << "wait status " << status;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"});
    EXPECT_EQ(read_file(path), "old");
}

TEST(OutputFaults, RemovePendingTempsLeavesOnlyTheTargets) {
    TempDir dir;
    const std::string path = dir.write("out.png", "old");
    auto file = AtomicFile::create(path);
    ASSERT_TRUE(file) << file.error();
    EXPECT_EQ(dir.entries().size(), 2u);
    lanecast::scenefile::remove_pending_temps();
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"});
    EXPECT_TRUE(file.value().commit()) << "a commit after the cleanup must fail";
    EXPECT_EQ(read_file(path), "old");
}

TEST(OutputFaults, FileSizeLimitFailsWithEfbigInsteadOfKillingTheProcess) {
    TempDir dir;
    const std::string path = dir.write("hits.csv", "old");
    const int status = in_child([&] {
        const rlimit limit{2000, 2000};
        return ::setrlimit(RLIMIT_FSIZE, &limit) == 0 && fails_with(path, 100000, "File too large");
    });
    EXPECT_TRUE(exited_ok(status)) << "wait status " << status;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"hits.csv"});
    EXPECT_EQ(read_file(path), "old");
}

TEST(OutputFaults, ReadOnlyDirectoryIsRefusedAtCreate) {
    TempDir dir;
    const std::string path = dir.write("out.svg", "old");
    ASSERT_EQ(::chmod(dir.path().c_str(), 0555), 0);
    // root ignores permission bits: drop to "nobody" in the child so the directory is read-only.
    const int status = in_child([&] {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) return false;
        return fails_with(path, 10, "cannot create file: Permission denied");
    });
    ::chmod(dir.path().c_str(), 0700);
    EXPECT_TRUE(exited_ok(status)) << "wait status " << status;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.svg"});
    EXPECT_EQ(read_file(path), "old");
}

TEST(OutputFaults, FullDeviceIsWrittenInPlaceAndReportsEnospc) {
    EXPECT_TRUE(fails_with("/dev/full", 10, "cannot write file: No space left on device"));
    struct stat st {};
    ASSERT_EQ(::stat("/dev/full", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/full was replaced";
}

/// A 64 KiB tmpfs mounted on `dir`/fs (needs CAP_SYS_ADMIN), unmounted on destruction.
class SmallTmpfs {
public:
    explicit SmallTmpfs(const TempDir& dir) : path_(dir.file("fs")) {
        ::mkdir(path_.c_str(), 0700);
        mounted_ = ::mount("tmpfs", path_.c_str(), "tmpfs", 0, "size=64k") == 0;
    }
    ~SmallTmpfs() {
        if (mounted_) ::umount(path_.c_str());
    }
    SmallTmpfs(const SmallTmpfs&) = delete;
    SmallTmpfs& operator=(const SmallTmpfs&) = delete;
    [[nodiscard]] bool mounted() const { return mounted_; }
    [[nodiscard]] std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
    bool mounted_ = false;
};

TEST(OutputFaults, FullFileSystemKeepsThePreviousFile) {
    TempDir dir;
    SmallTmpfs fs(dir);
    if (!fs.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (no CAP_SYS_ADMIN); /dev/full covers ENOSPC";
    const std::string path = fs.file("out.png");
    ASSERT_FALSE(write_file_atomic(path, "old"));
    EXPECT_TRUE(fails_with(path, 1 << 20, "No space left on device"));
    EXPECT_EQ(read_file(path), "old");
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(fs.file(""))) names.push_back(e.path().filename());
    EXPECT_EQ(names, std::vector<std::string>{"out.png"});
}

}  // namespace
