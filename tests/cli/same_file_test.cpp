// scenefile::same_file (docs/design.md §17): one file, however it is named.
#include <lanecast/scenefile/same_file.hpp>

#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include <unistd.h>

namespace {

using lanecast::scenefile::same_file;
using lanecast::testing::TempDir;
namespace fs = std::filesystem;

TEST(SameFile, ExistingFilesByInode) {
    TempDir dir;
    const std::string a = dir.write("a", "x"), b = dir.write("b", "x");
    ASSERT_EQ(::link(a.c_str(), dir.file("hard").c_str()), 0);
    fs::create_symlink(a, dir.file("soft"));
    EXPECT_TRUE(same_file(a, a));
    EXPECT_TRUE(same_file(a, dir.file("hard")));
    EXPECT_TRUE(same_file(dir.file("soft"), a));
    EXPECT_FALSE(same_file(a, b));
    EXPECT_FALSE(same_file(a, dir.file("new")));
}

TEST(SameFile, NewFilesByCanonicalPath) {
    TempDir dir;
    fs::create_directory(dir.file("sub"));
    fs::create_symlink("new", dir.file("dangling"));
    fs::create_symlink("dangling", dir.file("chain"));
    fs::create_directory_symlink(dir.file("sub"), dir.file("alias"));
    EXPECT_TRUE(same_file(dir.file("new"), dir.file("sub/../new")));
    EXPECT_TRUE(same_file(dir.file("chain"), dir.file("new")));
    EXPECT_TRUE(same_file(dir.file("alias/x"), dir.file("sub/x")));
    EXPECT_FALSE(same_file(dir.file("new"), dir.file("sub/new")));
}

}  // namespace
