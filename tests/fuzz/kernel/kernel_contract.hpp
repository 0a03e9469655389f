#pragma once
/// \file kernel_contract.hpp
/// What every answer must satisfy whatever the reference says (docs/design.md §4, §5, §14):
/// exact rules, checked on every answer of every fuzzed case.
#include "kernel_queries.hpp"

#include <string>

namespace lanecast_fuzz {

/// Empty if `a` keeps the contract, else why not: the call returned ok; an inactive lane, a
/// ray with a NaN or infinite component or a zero direction, and an empty interval are misses
/// (−1, +inf) and never occluded; a hit has 0 <= id < `objects` and lo < t < hi; an occlusion
/// answer equals (its nearest answer's t < hi).
[[nodiscard]] std::string contract_violation(const Answer& a, const std::vector<Answer>& all, std::size_t objects);

/// "query ray 3 (o=(…) d=(…) interval (lo, hi)): " for messages.
[[nodiscard]] std::string describe(const Answer& a);

}  // namespace lanecast_fuzz
