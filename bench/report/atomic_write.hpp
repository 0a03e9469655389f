#pragma once
// Output files that appear whole or not at all.
#include <string>

namespace report {

/// Writes `contents` to `path` through a temporary file in the same directory renamed over
/// it (rename(2) is atomic within a file system). Returns "" or a one-line error naming the file.
[[nodiscard]] std::string write_atomic(const std::string& path, const std::string& contents);

}  // namespace report
