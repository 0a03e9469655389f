#pragma once
// The bounds the stiff suite asserts per family, precision and formulation: measured over the
// default seeds and seeds 1..30, every mode, path and ISA (the numbers in stiff_bounds.cpp's
// comments), then given headroom. Errors are in units of u (2^-24 float, 2^-53 double); see
// numerics/verdict.hpp for the metrics.
#include <lanecast/scene.hpp>

#include <cstddef>
#include <string_view>

namespace stiff {

struct Bound {
    double p99;                 ///< scale-normalized error, 99th percentile, per mode and path
    double max_well;            ///< scale-normalized error, maximum over rays with kappa ≤ 4 (ErrorStats::kWellConditioned)
    double cond_max;            ///< conditioned error (error / kappa), maximum
    std::size_t misclassified;  ///< misclassified rays per mode and path, at most
    std::size_t hard;           ///< rays with a hard failure per mode and path, at most
};

/// The bound of `family` (a numerics::families() name) in float or double with `q`.
/// Fails the calling test (and returns a bound that admits nothing) for an unknown family.
[[nodiscard]] const Bound& bound(std::string_view family, bool is_float, lanecast::Quadratic q);

}  // namespace stiff
