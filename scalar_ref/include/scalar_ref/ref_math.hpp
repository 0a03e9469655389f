#pragma once
/// \file ref_math.hpp
/// The few math functions the reference needs, overloaded for every supported `Real`:
/// float, double, long double and __float128 (libquadmath). Each is correctly rounded
/// (IEEE 754 sqrt), so results are reproducible across compilers.
#include <cmath>
#include <limits>

// libquadmath's header lives in GCC's private include dir, which clang does not search;
// its two functions used here are declared directly when the header is not visible.
#if __has_include(<quadmath.h>)
#include <quadmath.h>
#else
extern "C" __float128 sqrtq(__float128) noexcept;
extern "C" __float128 fabsq(__float128) noexcept;
#endif

namespace scalar_ref {

/// √x, correctly rounded in the argument's precision; NaN for x < 0.
inline float ref_sqrt(float x) { return std::sqrt(x); }
/// √x, correctly rounded in the argument's precision; NaN for x < 0.
inline double ref_sqrt(double x) { return std::sqrt(x); }
/// √x, correctly rounded in the argument's precision; NaN for x < 0.
inline long double ref_sqrt(long double x) { return std::sqrt(x); }
/// √x, correctly rounded in the argument's precision; NaN for x < 0.
inline __float128 ref_sqrt(__float128 x) { return sqrtq(x); }

/// |x|.
inline float ref_fabs(float x) { return std::fabs(x); }
/// |x|.
inline double ref_fabs(double x) { return std::fabs(x); }
/// |x|.
inline long double ref_fabs(long double x) { return std::fabs(x); }
/// |x|.
inline __float128 ref_fabs(__float128 x) { return fabsq(x); }

/// +inf in `Real` (converted from double's +inf, which is exact for every supported type;
/// avoids relying on std::numeric_limits<__float128>, which strict modes lack).
template <class Real>
[[nodiscard]] constexpr Real ref_infinity() {
    return static_cast<Real>(std::numeric_limits<double>::infinity());
}

}  // namespace scalar_ref
