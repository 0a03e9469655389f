#pragma once
/// \file last_resort.hpp
/// What the tool does when an exception escapes everything (docs/design.md §17).

namespace lanecast::cli {

/// Sets the std::terminate handler: it removes every uncommitted output's temporary file, then
/// for std::bad_alloc prints "lanecast: out of memory" and exits with status 2; anything else
/// (a bug) aborts, so it still dumps core.
void install_last_resort() noexcept;

}  // namespace lanecast::cli
