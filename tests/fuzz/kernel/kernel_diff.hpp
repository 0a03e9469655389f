#pragma once
/// \file kernel_diff.hpp
/// The differential check of one fuzz case (docs/design.md §17): the scene built with brute
/// force, with the BVH and automatically, on every ISA this CPU runs; every query form in every
/// precision built; all of them bit for bit against the first (brute force, narrowest ISA),
/// every answer against the contract, and the nearest answers against the long double reference.
#include "kernel_case.hpp"

#include <string>

namespace lanecast_fuzz {

/// Empty if every check passes, else the first failure in one line (which build, query, ray).
[[nodiscard]] std::string run_case(const KernelCase& c);

}  // namespace lanecast_fuzz
