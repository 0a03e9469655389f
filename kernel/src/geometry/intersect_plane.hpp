#pragma once
// Vectorized ray–plane solve in point–normal form, t = (a − o)·n / (d·n) (docs/design.md §5):
// accurate for grazing rays, unlike −(n·o + w)/(n·d). Parallel rays give ±inf or NaN,
// which `accepted` rejects, as it rejects a ray lying in the plane (0/0).
#include "geometry/intersect_sphere.hpp"

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// The plane through point `p` (a above) with normal `n` against the rays of `r`; `ok`: the
/// lanes that hit.
template <class T, class Arch>
inline Batch<T, Arch> plane_hit(const RayLanes<T, Arch>& r, const Batch3<T, Arch>& p, const Batch3<T, Arch>& n,
                                Batch<T, Arch> eps, Mask<T, Arch>& ok) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    const B num = dot(p - r.o, n);
    const B den = dot(r.d, n);
    const B t = num / den;
    ok = r.valid & S::accepted(t, eps);
    return t;
}

}  // namespace
}  // namespace lanecast::detail
