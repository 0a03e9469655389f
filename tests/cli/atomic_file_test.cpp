// Outputs appear whole or not at all, and never leave temporary files behind.
#include <lanecast/scenefile/atomic_file.hpp>

#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

namespace {

using lanecast::scenefile::AtomicFile;
using lanecast::scenefile::write_file_atomic;
using lanecast::testing::read_file;
using lanecast::testing::TempDir;

TEST(AtomicFile, WritesAndReplaces) {
    TempDir dir;
    const std::string path = dir.file("out.txt");
    ASSERT_FALSE(write_file_atomic(path, "first\n"));
    EXPECT_EQ(read_file(path), "first\n");
    ASSERT_FALSE(write_file_atomic(path, "second\n"));
    EXPECT_EQ(read_file(path), "second\n");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, PermissionsFollowTheUmask) {
    TempDir dir;
    const std::string path = dir.file("out.txt");
    ASSERT_FALSE(write_file_atomic(path, ""));
    const mode_t mask = ::umask(0);
    ::umask(mask);
    struct stat st {};
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
}

TEST(AtomicFile, UncommittedLeavesTargetUntouched) {
    TempDir dir;
    const std::string path = dir.write("out.txt", "old");
    {
        auto file = AtomicFile::create(path);
        ASSERT_TRUE(file) << file.error();
        std::fputs("new partial", file->stream());
        EXPECT_EQ(dir.entries().size(), 2u);  // target and temporary
    }
    EXPECT_EQ(read_file(path), "old");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, MissingDirectoryIsAnError) {
    TempDir dir;
    const std::string path = dir.file("no-such-dir/out.txt");
    const auto err = write_file_atomic(path, "x");
    ASSERT_TRUE(err);
    EXPECT_EQ(*err, path + ": cannot create file: No such file or directory");
    EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFile, RenameOntoADirectoryFailsCleanly) {
    TempDir dir;
    std::filesystem::create_directory(dir.path() / "sub");
    std::filesystem::create_directory(dir.path() / "sub" / "inner");  // non-empty: rename fails
    const auto err = write_file_atomic(dir.file("sub"), "x");
    ASSERT_TRUE(err);
    EXPECT_EQ(err->rfind(dir.file("sub") + ": cannot write file: ", 0), 0u) << *err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"sub"});
}

}  // namespace
