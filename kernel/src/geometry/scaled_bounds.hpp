#pragma once
// The interval of a rescaled ray in its scaled units (traverse.hpp's rescale_lanes): a root t'
// found with direction d·2^−k is reported as t = t'·2^−k rounded to T, and that product can
// underflow (to 0, or onto tmin) or overflow (to inf). Scaling tmin and tmax by 2^k would then
// accept a t' whose reported t is not inside (tmin, tmax). These bounds are exact instead:
// t' > lo' ⇔ t'·s > tmin and t' < hi' ⇔ t'·s < tmax, with the products rounded in T.
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace lanecast::detail {

/// T's non-NaN values as integers in the same order (−0 and +0 both 0).
template <class T>
using OrderKey = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;

template <class T>
OrderKey<T> order_key(T x) noexcept {
    OrderKey<T> i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? OrderKey<T>(-(i & std::numeric_limits<OrderKey<T>>::max())) : i;
}

template <class T>
T from_order_key(OrderKey<T> k) noexcept {
    const OrderKey<T> i = k < 0 ? OrderKey<T>(-k | std::numeric_limits<OrderKey<T>>::min()) : k;
    T x;
    std::memcpy(&x, &i, sizeof x);
    return x;
}

/// The largest T x with p(x) false, for p monotone (false, then true) over [−inf, +inf] with
/// p(−inf) false and p(+inf) true: a bisection over order keys (at most 64 steps).
template <class T, class P>
OrderKey<T> last_false(P p) noexcept {
    using U = std::make_unsigned_t<OrderKey<T>>;  // b − a exceeds the signed range
    OrderKey<T> a = order_key(-std::numeric_limits<T>::infinity()), b = order_key(std::numeric_limits<T>::infinity());
    while (U(U(b) - U(a)) > 1) {
        const OrderKey<T> m = OrderKey<T>(U(a) + U(U(b) - U(a)) / 2);
        (p(from_order_key<T>(m)) ? b : a) = m;
    }
    return a;
}

/// Scaled bounds (lo', hi') of the interval (lo, hi), lo < hi, for t = t'·s: accept t' iff
/// lo' < t' < hi'.
template <class T>
void scaled_bounds(T lo, T hi, T s, T& lo_scaled, T& hi_scaled) noexcept {
    lo_scaled = from_order_key<T>(last_false<T>([&](T x) { return x * s > lo; }));
    hi_scaled = from_order_key<T>(last_false<T>([&](T x) { return x * s >= hi; }) + 1);
}

}  // namespace lanecast::detail
