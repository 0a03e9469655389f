#pragma once
/// \file float_cast.hpp
/// double → float without undefined behaviour for values beyond float's range.
#include <cfloat>
#include <cmath>
#include <limits>

namespace lanecast::scenefile::detail {

/// Round to nearest float; beyond ±FLT_MAX the result is ±inf (a plain cast is undefined
/// behaviour there, [conv.double]). NaN stays NaN.
[[nodiscard]] inline float to_float(double x) noexcept {
    if (std::fabs(x) > static_cast<double>(FLT_MAX))
        return std::signbit(x) ? -std::numeric_limits<float>::infinity()
                               : std::numeric_limits<float>::infinity();
    return static_cast<float>(x);
}

}  // namespace lanecast::scenefile::detail
