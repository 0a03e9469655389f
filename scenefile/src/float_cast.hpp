#pragma once
/// \file float_cast.hpp
/// double → float without undefined behaviour for values beyond float's range.
#include <cfloat>
#include <cmath>
#include <limits>

namespace lanecast::scenefile::detail {

/// Round to nearest (ties to even), as IEEE 754 does, but defined for every input: a plain
/// cast of a value beyond ±FLT_MAX is undefined behaviour ([conv.double]). From the midpoint
/// FLT_MAX + ulp/2 = 0x1.ffffffp127 up the result is ±inf; just above FLT_MAX it is ±FLT_MAX.
/// NaN stays NaN.
[[nodiscard]] inline float to_float(double x) noexcept {
    const double magnitude = std::fabs(x);
    if (magnitude >= 0x1.ffffffp127) {
        return std::signbit(x) ? -std::numeric_limits<float>::infinity()
                               : std::numeric_limits<float>::infinity();
    }
    if (magnitude > static_cast<double>(FLT_MAX)) return std::signbit(x) ? -FLT_MAX : FLT_MAX;
    return static_cast<float>(x);
}

}  // namespace lanecast::scenefile::detail
