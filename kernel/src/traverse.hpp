#pragma once
// Nearest hit of W rays over a whole scene: every sphere in id order, then every plane.
// Only t and the id travel through the loop; geometry is computed after the reduction.
#include "intersect_plane.hpp"
#include "kernel_set.hpp"

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Per-packet terms of W rays: d·d, its reciprocal, and which lanes are valid rays
/// (active, finite, with d·d a normal finite number — else the lane misses, DESIGN.md §5).
template <class T, class Arch>
inline RayLanes<T, Arch> make_lanes(typename Simd<T, Arch>::B ox, typename Simd<T, Arch>::B oy,
                                    typename Simd<T, Arch>::B oz, typename Simd<T, Arch>::B dx,
                                    typename Simd<T, Arch>::B dy, typename Simd<T, Arch>::B dz,
                                    typename Simd<T, Arch>::M active) noexcept {
    using B = typename Simd<T, Arch>::B;
    RayLanes<T, Arch> r{ox, oy, oz, dx, dy, dz, {}, {}, active};
    const B big(std::numeric_limits<T>::max());
    r.valid = r.valid & (xsimd::abs(ox) <= big) & (xsimd::abs(oy) <= big) & (xsimd::abs(oz) <= big);
    r.a = dx * dx + dy * dy + dz * dz;
    r.valid = r.valid & (r.a >= B(std::numeric_limits<T>::min())) & (r.a <= big);
    r.inv_a = B(T(1)) / r.a;
    return r;
}

/// Every plane against W rays. Planes are visited after spheres (or after a tile's
/// front-to-back spheres), so ids are not increasing here: ties are broken explicitly.
template <class T, class Arch>
inline void planes_nearest(const PlaneView<T>& pl, const RayLanes<T, Arch>& r, typename Simd<T, Arch>::B eps,
                           typename Simd<T, Arch>::B& best_t, typename Simd<T, Arch>::B& best_id) noexcept {
    using S = Simd<T, Arch>;
    for (std::size_t i = 0; i < pl.n; ++i) {
        typename S::M ok;
        const auto t = plane_hit<T, Arch>(r, pl.px[i], pl.py[i], pl.pz[i], pl.nx[i], pl.ny[i], pl.nz[i], eps, ok);
        S::template commit<true>(ok, t, typename S::B(pl.id[i]), best_t, best_id);
    }
}

/// Visits all objects for one vector of rays; `best_t`/`best_id` start at +inf/−1.
template <class T, class Arch, unsigned F>
inline void traverse(const SceneView<T>& s, const RayLanes<T, Arch>& r,
                     typename Simd<T, Arch>::B& best_t, typename Simd<T, Arch>::B& best_id) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    using M = typename S::M;
    const B eps(s.epsilon);
    if constexpr ((F & kSpheres) != 0) {
        const SphereView<T>& sp = s.spheres;
        for (std::size_t i = 0; i < sp.n; ++i) {
            M ok;
            B t;
            if constexpr ((F & kTextbook) != 0)
                t = sphere_textbook<T, Arch>(r, sp.cx[i], sp.cy[i], sp.cz[i], sp.r2[i], eps, ok);
            else
                t = sphere_stable<T, Arch>(r, sp.cx[i], sp.cy[i], sp.cz[i], sp.r2[i], eps, ok);
            if (xsimd::none(ok)) continue;
            S::template commit<false>(ok, t, B(sp.id[i]), best_t, best_id);
        }
    }
    if constexpr ((F & kPlanes) != 0) planes_nearest<T, Arch>(s.planes, r, eps, best_t, best_id);
}

}  // namespace
}  // namespace lanecast::detail
