#pragma once
/// \file cli_run.hpp
/// Runs the built `lanecast` binary (path from the LANECAST_EXE compile definition) with its
/// working directory in a fresh temporary directory.
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace lanecast::testing {

/// What one run of the tool did.
struct RunResult {
    int status = -1;  ///< exit status, or -1 if it did not exit normally
    std::string out;  ///< standard output
    std::string err;  ///< standard error
};

/// Fixture: `dir` is the tool's working directory; its output is captured elsewhere, so
/// dir.entries() shows exactly the files the tool left.
class CliTest : public ::testing::Test {
protected:
    /// Runs `PREFIX lanecast ARGS` in dir (passed through /bin/sh: no spaces in paths); PREFIX is
    /// e.g. "prlimit --fsize=2000".
    RunResult run(const std::string& args, const std::string& prefix = "") const;

    /// Runs `PREFIX lanecast ARGS | READER` in dir: `status` is the tool's own (as with run(),
    /// 128 + N when a signal N ended it), `out` what READER printed.
    RunResult run_piped(const std::string& args, const std::string& reader, const std::string& prefix = "") const;

    /// Writes `contents` to dir/name: an earlier output that a failed run must leave as it was.
    void keep(const std::string& name, const std::string& contents);
    /// Expects dir to hold exactly the kept files, unchanged, and `others` (sorted names).
    void expect_kept(const std::vector<std::string>& others = {}) const;

    /// The lines of `text` without their newlines.
    static std::vector<std::string> lines(const std::string& text);

    TempDir dir;

private:
    TempDir capture_;
    std::map<std::string, std::string> kept_;
};

}  // namespace lanecast::testing
