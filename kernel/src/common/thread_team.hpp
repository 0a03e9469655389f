#pragma once
// Whether a parallel region's threads can be started (docs/design.md §17). libgomp ends the
// process ("Thread creation failed", exit 1) when it cannot create a team's thread, and a caller
// cannot catch that; so where a limit can refuse threads (RLIMIT_NPROC, RLIMIT_AS), the team is
// started once by hand first and the region runs with the threads that could be started.

namespace lanecast::detail {

/// How many threads of a team could be started.
struct TeamProbe {
    int threads;  ///< 1..team, the calling thread included
    int error;    ///< errno of the first thread that could not be started, 0 when all were
};

/// Starts `team` − 1 threads (default attributes, as libgomp's), all alive at once, then ends
/// them and waits until the kernel has released them, so a region started right after can
/// create as many. Returns {team, 0} at once when team <= 1, or when neither RLIMIT_NPROC (unlimited,
/// or the real user is root) nor RLIMIT_AS (unlimited) can refuse a thread, or when a team at
/// least as large was started under the same limits before (once shown, trusted: a probe costs
/// tens of microseconds a thread). Other processes of the same user may take the freed slots
/// later: the probe narrows that race, it does not close it.
/// Never throws, allocates nothing.
[[nodiscard]] TeamProbe probe_team(int team) noexcept;

}  // namespace lanecast::detail
