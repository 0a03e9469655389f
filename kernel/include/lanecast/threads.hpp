#pragma once
/// \file threads.hpp
/// Thread counts (docs/design.md §17): one range for every entry that takes one — RenderOptions::
/// threads, display(), the tool's `--threads` and the Python module's `threads=`.
#include <lanecast/export.hpp>

#include <string>

namespace lanecast {

/// The largest thread count any entry accepts. Valid counts are 0 (all cores: as many of this
/// machine's processors as can be started, at least the calling thread) through kMaxThreads
/// (exactly that many; a render that cannot start them fails with Status::out_of_memory).
/// Beyond a few thousand threads each thread's stack alone would take gigabytes of address space.
inline constexpr int kMaxThreads = 1024;

/// "" when 0 <= threads <= kMaxThreads, else a one-line message:
/// "threads: must be from 0 (all cores) to 1024, got 100000".
[[nodiscard]] LANECAST_API std::string check_threads(int threads);

}  // namespace lanecast
