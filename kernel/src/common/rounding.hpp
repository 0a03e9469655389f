#pragma once
// Directed rounding of doubles to float, the one outward-rounding helper of the kernel: the BVH's
// sphere boxes (bvh_scene.cpp), its traversal's box-space bounds (bvh_traverse.hpp) and the
// binned renderers' early-exit keys (ortho_bins.cpp, pinhole_bins.cpp) all need a float that
// is certainly on one side of a double. Rounding to nearest and then stepping one ulp where it
// went the wrong way, by the bits: no std::nextafter (a libm call) on paths that run per box
// side or per ray.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace lanecast::detail {

/// The float just below f (−denorm_min for ±0); f finite or +inf.
inline float float_step_down(float f) noexcept {
    if (f == 0) return -std::numeric_limits<float>::denorm_min();
    const std::uint32_t b = std::bit_cast<std::uint32_t>(f);
    return std::bit_cast<float>(f > 0 ? b - 1 : b + 1);
}

/// The largest float <= x (−inf below float's range; NaN stays NaN).
inline float float_below(double x) noexcept {
    const float f = float(x);
    return double(f) > x && f != -INFINITY ? float_step_down(f) : f;
}

/// The smallest float >= x (+inf above float's range; NaN stays NaN).
inline float float_above(double x) noexcept {
    const float f = float(x);
    return double(f) < x && f != INFINITY ? -float_step_down(-f) : f;
}

}  // namespace lanecast::detail
