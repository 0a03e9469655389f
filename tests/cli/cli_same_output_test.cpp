// Two outputs on one file (docs/design.md §17): `render -o F --hits F`, also through a hard or
// symbolic link or another spelling of a path not created yet, is refused with exit status 2 and
// one line before anything is written (it used to keep only the PNG).
#include "cli_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include <unistd.h>

namespace {

using lanecast::testing::CliTest;
using Names = std::vector<std::string>;

class CliSameOutput : public CliTest {
protected:
    /// Runs render with these outputs and expects the refusal naming `hits` and `png`.
    void expect_refused(const std::string& png, const std::string& hits) {
        const auto r = run("render -o " + png + " --hits " + hits);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(lines(r.err), Names{"lanecast: " + hits + ": --hits names the same file as -o " + png +
                                      " (each output needs its own file)"});
    }
};

TEST_F(CliSameOutput, OnePathTwiceIsRefused) {
    expect_refused("same.out", "same.out");
    EXPECT_TRUE(dir.entries().empty());
}

TEST_F(CliSameOutput, AHardLinkIsRefused) {
    keep("a.png", "old picture");
    ASSERT_EQ(::link(dir.file("a.png").c_str(), dir.file("b.csv").c_str()), 0);
    expect_refused("a.png", "b.csv");
    expect_kept({"b.csv"});
}

TEST_F(CliSameOutput, ASymbolicLinkIsRefused) {
    keep("a.png", "old picture");
    std::filesystem::create_symlink("a.png", dir.file("link.csv"));
    expect_refused("a.png", "link.csv");
    expect_kept({"link.csv"});
}

TEST_F(CliSameOutput, ADanglingLinkToTheOtherNewFileIsRefused) {
    std::filesystem::create_symlink("new.png", dir.file("link.csv"));
    expect_refused("new.png", "link.csv");
    EXPECT_EQ(dir.entries(), Names{"link.csv"});
}

TEST_F(CliSameOutput, AnotherSpellingOfANewPathIsRefused) {
    std::filesystem::create_directory(dir.file("sub"));
    expect_refused("sub/../x.out", "./x.out");
    EXPECT_EQ(dir.entries(), Names{"sub"});
}

TEST_F(CliSameOutput, DifferentFilesAreWritten) {
    const auto r = run("render -o x.png --hits x.csv --quiet");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(dir.entries(), (Names{"x.csv", "x.png"}));
}

}  // namespace
