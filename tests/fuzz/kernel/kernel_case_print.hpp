#pragma once
/// \file kernel_case_print.hpp
/// A fuzz case as text, to turn a crash file into a named regression test.
#include "kernel_case.hpp"

#include <string>

namespace lanecast_fuzz {

/// The case's objects, epsilon, formulation, rays, intervals and masks, one per line, numbers
/// in hexadecimal floating point (exact). The first `max_objects` objects only.
[[nodiscard]] std::string print_case(const KernelCase& c, std::size_t max_objects = 32);

}  // namespace lanecast_fuzz
