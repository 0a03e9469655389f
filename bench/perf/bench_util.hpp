#pragma once
/// \file bench_util.hpp
/// Counters, the once-per-benchmark correctness check, and registration defaults.
#include <benchmark/benchmark.h>

#include <functional>
#include <string>

namespace lanecast::bench {

/// Per-core brute-force bounds of docs/design.md §9 (ray–object tests per second, Zen 5, one core).
inline constexpr double kBoundGeneralFloat = 8e9;
/// docs/design.md §9 gives no general-double bound; half the float one (8 double lanes per zmm
/// instead of 16 float lanes, same instruction costs).
inline constexpr double kBoundGeneralDouble = 4e9;
inline constexpr double kBoundOrthoFloat = 12e9;
inline constexpr double kBoundOrthoDouble = 3.5e9;

/// Items processed and "rays/s" = rays per iteration; with tests_per_iter > 0 also "tests/s"
/// (ray–object tests, rays × objects) and, with bound > 0, "limit_fraction" = tests/s ÷ bound.
/// Call after the timing loop.
void set_rate_counters(benchmark::State& state, double rays_per_iter, double tests_per_iter = 0,
                       double bound = 0);

/// Runs `check` the first time `key` is seen and remembers its message (empty = passed), so
/// the check runs once per benchmark however often Google Benchmark calls it. A failure is
/// printed to stderr at once ("lanecast_bench: check failed: <key>: <message>") and counted.
[[nodiscard]] const std::string& check_once(const std::string& key, const std::function<std::string()>& check);

/// How many checks have failed so far (main's exit status is 1 if any did).
[[nodiscard]] int failed_checks() noexcept;

/// If `message` is not empty, reports it with SkipWithError and returns true.
[[nodiscard]] bool skip_on_error(benchmark::State& state, const std::string& message);

/// Registers `fn` as `name` with the program's defaults: milliseconds, a short minimum time so
/// that the whole program stays under 3 minutes, and the benchmark thread's CPU time — robust
/// when other processes share the cores. Multi-threaded renders add UseRealTime() (the CPU
/// time of one thread would not measure them); on an idle machine the two agree for one thread.
benchmark::internal::Benchmark* add(const std::string& name, std::function<void(benchmark::State&)> fn);

/// Whether the rows of 10^7 spheres are registered: the environment variable
/// LANECAST_BENCH_HUGE=1 (they take minutes and gigabytes, so never in CI).
[[nodiscard]] bool huge_enabled();

}  // namespace lanecast::bench
