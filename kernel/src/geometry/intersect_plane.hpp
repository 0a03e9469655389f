#pragma once
// Vectorized ray–plane solve in point–normal form, t = (a − o)·n / (d·n) (docs/design.md §5):
// accurate for grazing rays, unlike −(n·o + w)/(n·d). Parallel rays give ±inf or NaN,
// which `accepted` rejects, as it rejects a ray lying in the plane (0/0).
#include "geometry/intersect_sphere.hpp"

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

template <class T, class Arch>
inline typename Simd<T, Arch>::B plane_hit(const RayLanes<T, Arch>& r, typename Simd<T, Arch>::B px,
                                           typename Simd<T, Arch>::B py, typename Simd<T, Arch>::B pz,
                                           typename Simd<T, Arch>::B nx, typename Simd<T, Arch>::B ny,
                                           typename Simd<T, Arch>::B nz, typename Simd<T, Arch>::B eps,
                                           typename Simd<T, Arch>::M& ok) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    const B num = (px - r.ox) * nx + (py - r.oy) * ny + (pz - r.oz) * nz;
    const B den = r.dx * nx + r.dy * ny + r.dz * nz;
    const B t = num / den;
    ok = r.valid & S::accepted(t, eps);
    return t;
}

}  // namespace
}  // namespace lanecast::detail
