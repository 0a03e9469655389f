#pragma once
// Run time per ray–object test, measured with std::chrono::steady_clock (docs/design.md §8; the
// Google Benchmark programs in bench/perf are the place for throughput studies).
#include "report_rows.hpp"

namespace report {

/// Median over `repetitions` samples of the ns per ray–object test of `v` on `isa`: 1024 rays
/// in packets of 8 against 256 spheres (general rays aimed through the cluster, or a 32 × 32
/// orthographic grid over it), each sample ~20 ms long. Precondition: this CPU runs `isa`.
[[nodiscard]] double ns_per_test(const Variant& v, lanecast::Isa isa, int repetitions);

}  // namespace report
