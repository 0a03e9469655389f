#pragma once
/// \file ulp.hpp
/// Distances between floating-point results in units in the last place.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace lctest {

/// Number of representable T between a and b (0 if a == b, including ±0 and equal
/// infinities); the maximum value if either is NaN or only one is infinite.
template <class T>
[[nodiscard]] std::uint64_t ulp_distance(T a, T b) {
    if (a == b) return 0;
    if (!std::isfinite(a) || !std::isfinite(b)) return std::numeric_limits<std::uint64_t>::max();
    using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    constexpr U sign = U(1) << (8 * sizeof(T) - 1);
    // Map to a monotone signed line: negative values mirror below zero.
    auto key = [](T x) {
        const U u = std::bit_cast<U>(x);
        return (u & sign) != 0 ? -static_cast<std::int64_t>(u & ~sign) : static_cast<std::int64_t>(u);
    };
    const std::int64_t d = key(a) - key(b);
    return static_cast<std::uint64_t>(d < 0 ? -d : d);
}

/// |a − b| in units of ulp(scale): the error of a result computed to the absolute accuracy
/// of `scale` (e.g. t = fz − √Δ, accurate to ulp(|fz| + r) rather than to ulp(t)).
template <class T>
[[nodiscard]] double scaled_ulps(T a, T b, T scale) {
    if (a == b) return 0;
    const T s = std::fabs(scale);
    const double ulp = double(std::nextafter(s, std::numeric_limits<T>::infinity()) - s);
    return std::fabs(double(a) - double(b)) / ulp;
}

/// True if a and b are the same bits (t of two kernels that must agree exactly).
template <class T>
[[nodiscard]] bool same_bits(T a, T b) {
    using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    return std::bit_cast<U>(a) == std::bit_cast<U>(b);
}

}  // namespace lctest
