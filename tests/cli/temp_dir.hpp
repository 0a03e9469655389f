#pragma once
/// \file temp_dir.hpp
/// A fresh directory per test, removed afterwards.
#include <filesystem>
#include <string>
#include <vector>

namespace lanecast::testing {

/// Creates a unique empty directory under the system temp dir; removes it on destruction.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    [[nodiscard]] const std::filesystem::path& path() const { return path_; }
    /// path() / name, as a string.
    [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }
    /// Writes `contents` to path() / name and returns its path.
    std::string write(const std::string& name, const std::string& contents) const;
    /// The names of the entries in path(), sorted (to check that no temporary file is left).
    [[nodiscard]] std::vector<std::string> entries() const;

private:
    std::filesystem::path path_;
};

/// The whole file, or "" if it cannot be read.
[[nodiscard]] std::string read_file(const std::string& path);

}  // namespace lanecast::testing
