#pragma once
/// \file accuracy_bounds.hpp
/// The asserted accuracy bounds of the kernel against the scalar reference (docs/design.md §7,
/// §8), in one plain header so that the equivalence suites (tests/kernel) and the benchmarks'
/// reference checks (bench/perf) assert the same numbers. What each bound was measured on, and
/// its measured maximum over seeds 1..30 (tests/seed_sweep), is stated at the suite that
/// measures it; every maximum is within 4× of the measurement unless the comment says why.

namespace lanecast::bounds {

/// A bound on a t error: its maximum and its 99.9th percentile over a sweep.
struct ErrorBound {
    double max;
    double p999;
};

/// Relative width of every ambiguity band (near-tangent, near-tie, origin on a surface,
/// grazing plane) inside which two correct implementations may disagree on the id.
inline constexpr double kBand = 1e-4;

/// General rays, same precision and formulation: ulp distance of t
/// (tests/kernel/equivalence_bounds.hpp). Seeds 1..30, every general entry point: stable max
/// 118 ulp in float (26–118 per entry point), 35 in double (32–35), p99.9 ≤ 3; textbook max 1.
inline constexpr ErrorBound kGeneralStableFloat{256, 4};
inline constexpr ErrorBound kGeneralStableDouble{128, 4};
inline constexpr ErrorBound kGeneralTextbook{2, 1};

/// The general bound for precision T and formulation `stable`.
template <class T>
[[nodiscard]] constexpr const ErrorBound& general_bound(bool stable) {
    if (!stable) return kGeneralTextbook;
    return sizeof(T) == sizeof(float) ? kGeneralStableFloat : kGeneralStableDouble;
}

/// Direction exactly (0, 0, −1), same precision: stable in ulp(|o − c| + r) of the winning
/// sphere (ulp of t for a plane); textbook bit for bit (tests/kernel/equivalence_coherent_test.cpp).
inline constexpr ErrorBound kOrthoStable{8, 2};
/// Renders, stable, against scalar_ref: that error divided by the pixel's condition factor
/// 1 + ρ/√(r² − ρ²), which grows towards the rim (tests/kernel/render_oracle_test.cpp).
/// Seeds 1..30: max 1.89, p99.9 0.92, float and double (raw: 9.1 and 7.4 next to a rim).
inline constexpr ErrorBound kOrthoRenderConditioned{4, 2};
inline constexpr ErrorBound kOrthoTextbook{0, 0};

/// Float kernel against the double reference from the same float inputs: relative t error,
/// and for spheres the scale-normalized |Δt|·|d| / (u·S), S = |o| + |c| + r, u = 2^-24
/// (tests/kernel/equivalence_float_double_test.cpp).
inline constexpr ErrorBound kFloatVsDoubleRelative{2e-3, 1e-4};
inline constexpr double kMaxNormalizedStable = 128;
inline constexpr double kMaxNormalizedTextbook = 512;

}  // namespace lanecast::bounds
