#pragma once
// How much memory a request may still allocate (docs/design.md §17), so that renders whose
// buffers cannot fit are refused up front instead of dying in std::bad_alloc or the OOM killer.
#include <cstddef>

namespace lanecast::detail {

/// The tightest of the limits that apply to this process, each as bytes still free:
/// RLIMIT_AS minus the current address-space size (/proc/self/statm), RLIMIT_DATA minus the
/// current data size, the cgroup's memory.max minus memory.current (cgroup v2), and
/// MemAvailable of /proc/meminfo. `source` names the one that binds ("RLIMIT_AS", ...); with
/// none readable, bytes is SIZE_MAX and source "unlimited".
struct MemoryBudget {
    std::size_t bytes;
    const char* source;
    /// Bytes to keep free besides the request's buffers: address-space limits also count each
    /// worker thread's stack and malloc arena (8 + 64 MiB on glibc), resident limits only a
    /// small slack for everything else the process allocates meanwhile.
    [[nodiscard]] std::size_t reserve(int threads) const noexcept;
};

/// Reads the limits now (a few small /proc reads; no allocation that could throw).
[[nodiscard]] MemoryBudget available_memory() noexcept;

}  // namespace lanecast::detail
