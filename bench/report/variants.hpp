#pragma once
// Measures every report row: each variant timed once, then judged on every family it can cast.
#include "report_rows.hpp"

namespace report {

/// The rows of all_variants() × families on `isa`, or a one-line error. General variants are
/// judged on each family drawn in general mode through RayPackets; orthographic variants on
/// each family drawn in ortho mode through CoherentPackets.
[[nodiscard]] lanecast::Expected<std::vector<Row>> measure_rows(lanecast::Isa isa, int repetitions);

}  // namespace report
