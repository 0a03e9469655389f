#pragma once
// Shared helpers of scalar_ref_selftest: a failure counter and type names.
#include <scalar_ref/scalar_ref.hpp>

#include <cstdio>
#include <string>
#include <type_traits>

namespace selftest {

/// Number of failed checks so far.
inline int failures = 0;

/// Counts and prints a failed check.
inline void check(bool ok, const std::string& what) {
    if (ok) return;
    ++failures;
    std::fprintf(stderr, "scalar_ref_selftest: FAIL: %s\n", what.c_str());
}

/// Printable value of any Real (long double holds float/double exactly; enough for messages).
template <class Real>
std::string str(Real v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.21Lg", static_cast<long double>(v));
    return buf;
}

/// "float", "double", "long double", "__float128".
template <class Real>
const char* type_name() {
    if constexpr (sizeof(Real) == sizeof(float)) return "float";
    else if constexpr (sizeof(Real) == sizeof(double)) return "double";
    else if constexpr (std::is_same_v<Real, long double>) return "long double";
    else return "__float128";
}

/// "stable" or "textbook".
inline const char* quad_name(scalar_ref::Quadratic q) {
    return q == scalar_ref::Quadratic::stable ? "stable" : "textbook";
}

/// Ray-level cases (selftest.cpp) for every precision and formulation.
void run_hit_cases();

/// Render and display cases (selftest_render.cpp) for every precision and formulation.
void run_render_cases();

/// Pinhole camera and interval/occlusion cases (selftest_camera.cpp).
void run_camera_cases();

}  // namespace selftest
