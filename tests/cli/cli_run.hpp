#pragma once
/// \file cli_run.hpp
/// Runs the built `lanecast` binary (path from the LANECAST_EXE compile definition) with its
/// working directory in a fresh temporary directory.
#include "temp_dir.hpp"

#include <gtest/gtest.h>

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

    /// The lines of `text` without their newlines.
    static std::vector<std::string> lines(const std::string& text);

    TempDir dir;

private:
    TempDir capture_;
};

}  // namespace lanecast::testing
