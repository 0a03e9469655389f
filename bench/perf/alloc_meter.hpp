#pragma once
/// \file alloc_meter.hpp
/// Bytes allocated through operator new by this program, now and at the peak (alloc_meter.cpp
/// replaces the global operator new/delete): what build/<n>/kernel reports as peak memory.
#include <cstddef>

namespace lanecast::bench {

[[nodiscard]] std::size_t allocated_now() noexcept;
/// The peak since the last reset_peak().
[[nodiscard]] std::size_t allocated_peak() noexcept;
void reset_peak() noexcept;

}  // namespace lanecast::bench
