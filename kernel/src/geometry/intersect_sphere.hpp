#pragma once
// Vectorized ray–sphere solves, one sphere against W rays. Both formulations of docs/design.md §6.
// `inv_a` = 1/(d·d) is hoisted per packet: it replaces the divides by a (b′/a and q/a).
#include "common/batch3.hpp"

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Rays of one vector with their per-packet terms.
template <class T, class Arch>
struct RayLanes {
    using B = Batch<T, Arch>;
    using M = Mask<T, Arch>;
    Batch3<T, Arch> o, d;  ///< origin and direction
    B a, inv_a;  ///< d·d and its reciprocal
    B sqrt_a;    ///< |d|: √(aΔ) is taken as √a·√Δ, which cannot overflow while t is finite
    M valid;     ///< active, finite, d non-zero (and d·d normal after rescaling)
    B eps;       ///< tmin: the scene's epsilon or the ray's interval, in the lane's rescaled units
    B tmax;      ///< the interval's upper end (+inf by default), in the same units
    B t_scale;   ///< multiply a rescaled lane's t by this (1 for the others)
    bool scaled; ///< some lane was rescaled
};

/// Stable solve: Ray Tracing Gems (2019) ch. 7, eqs. 7–10. b′ = −f·d, the perpendicular
/// form Δ = r² − |f + (b′/a) d|² (no cancellation for far, small spheres), and the Press
/// root q = b′ + sign(b′)√(aΔ) with roots c/q and q/a (no cancellation near huge spheres).
/// q = 0 only when b′ = 0 and Δ = 0: the origin is the tangent point, both roots are 0 and
/// the 0/0 = NaN produced is rejected like the root it stands for. `c_term()` gives
/// c = |f|² − r²; it is asked for only once some lane has Δ ≥ 0, since most spheres miss.
template <class T, class Arch, class CTerm>
inline Batch<T, Arch> stable_roots(const RayLanes<T, Arch>& r, const Batch3<T, Arch>& f, Batch<T, Arch> r2,
                                   Batch<T, Arch> eps, Mask<T, Arch>& ok, CTerm c_term) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    const B bp = -dot(f, r.d);
    const B k = bp * r.inv_a;
    const Batch3<T, Arch> g = f + k * r.d;
    const B delta = r2 - dot(g, g);
    ok = r.valid & (delta >= B(T(0)));
    if (xsimd::none(ok)) return B(T(0));
    const B c = c_term();
    const B sq = r.sqrt_a * xsimd::sqrt(delta);
    const auto ahead = bp > B(T(0));
    const B q = bp + xsimd::select(ahead, sq, -sq);
    const B t_cq = c / q;
    const B t_qa = q * r.inv_a;
    return S::choose_root(xsimd::select(ahead, t_cq, t_qa), xsimd::select(ahead, t_qa, t_cq), eps, ok);
}

/// The stable solve of one sphere (squared radius r2) for the rays of `r`, given their
/// offsets f = o − centre; `ok`: the lanes with an accepted root.
template <class T, class Arch>
inline Batch<T, Arch> sphere_stable(const RayLanes<T, Arch>& r, const Batch3<T, Arch>& f, Batch<T, Arch> r2,
                                    Batch<T, Arch> eps, Mask<T, Arch>& ok) noexcept {
    return stable_roots(r, f, r2, eps, ok, [&] { return dot(f, f) - r2; });
}

/// Textbook solve, the chapter's Listing 3.6: a = d·d, b = 2 f·d, c = f·f − r²,
/// disc = b² − 4ac, t = (−b ∓ √disc)/2a (1/2a hoisted as inv_a/2, exact). Same parameters
/// as sphere_stable.
template <class T, class Arch>
inline Batch<T, Arch> sphere_textbook(const RayLanes<T, Arch>& r, const Batch3<T, Arch>& f, Batch<T, Arch> r2,
                                      Batch<T, Arch> eps, Mask<T, Arch>& ok) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    const B b = B(T(2)) * dot(f, r.d);
    const B c = dot(f, f) - r2;
    const B disc = b * b - B(T(4)) * r.a * c;
    ok = r.valid & (disc >= B(T(0)));
    if (xsimd::none(ok)) return B(T(0));
    const B e = xsimd::sqrt(disc);
    const B inv_denom = r.inv_a * B(T(0.5));
    return S::choose_root((-b - e) * inv_denom, (-b + e) * inv_denom, eps, ok);
}

}  // namespace
}  // namespace lanecast::detail
