#pragma once
/// \file same_file.hpp
/// Whether two output paths name one file (docs/design.md §17): two outputs written there would
/// leave only the last one committed.
#include <string>

namespace lanecast::scenefile {

/// True when `a` and `b` name the same file: the same path; or both exist and have the same
/// st_dev and st_ino (hard links, symbolic links to one file, "-" for standard output's file);
/// or neither exists and they resolve to the same canonical path (symbolic links followed, the
/// dangling ones too; "." and ".." removed). Never throws except std::bad_alloc.
[[nodiscard]] bool same_file(const std::string& a, const std::string& b);

}  // namespace lanecast::scenefile
