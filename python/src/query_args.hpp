#pragma once
/// \file query_args.hpp
/// What the query bindings (queries.cpp, cast_rays.cpp) share: the thread count and the
/// ValueError of a kernel status (docs/design.md §16).
#include <lanecast/status.hpp>

#include <string>

namespace lanecast::python {

/// The count, validated as the library's RenderOptions::threads is (check_threads): 0 (all
/// cores) to lanecast.MAX_THREADS, else ValueError("threads: must be from 0 ...").
[[nodiscard]] unsigned thread_count(int threads);

/// ValueError for a kernel status, e.g. "precision='float': the scene was not built for this
/// precision"; `f32` tells which precision was asked for.
[[noreturn]] void raise_status(Status status, bool f32);

}  // namespace lanecast::python
