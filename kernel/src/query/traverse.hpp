#pragma once
// Nearest hit of W rays over a whole scene: every sphere in id order, then every plane.
// Only t and the id travel through the loop; geometry is computed after the reduction.
#include "common/variant.hpp"
#include "geometry/intersect_plane.hpp"
#include "geometry/ortho_solve.hpp"
#include "geometry/scaled_bounds.hpp"
#include "scene/scene_view.hpp"

#include <cmath>
#include <cstring>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Rescales lanes whose d·d is not a normal number (|d| beyond ~2^±63 in float) by a power
/// of two, d' = d·2^−k with k the exponent of max |d|: exact, and t' = t·2^k, so the interval
/// becomes about [tmin·2^k, tmax·2^k] — exactly the t' whose t'·2^−k, rounded as it is reported,
/// lies inside (tmin, tmax) (scaled_bounds.hpp) — and t is scaled back after the traversal.
/// Rare: scalar code.
template <class T, class Arch>
void rescale_lanes(RayLanes<T, Arch>& r, Mask<T, Arch> odd) noexcept {
    using B = typename Simd<T, Arch>::B;
    constexpr int W = Simd<T, Arch>::W;
    alignas(64) T dx[W], dy[W], dz[W], lo[W], hi[W], scale[W], flag[W];
    r.d.x.store_aligned(dx), r.d.y.store_aligned(dy), r.d.z.store_aligned(dz);
    r.eps.store_aligned(lo), r.tmax.store_aligned(hi);
    xsimd::select(odd, B(T(1)), B(T(0))).store_aligned(flag);
    for (int l = 0; l < W; ++l) {
        scale[l] = T(1);
        if (flag[l] == T(0)) continue;
        const int k = std::ilogb(std::fmax(std::fabs(dx[l]), std::fmax(std::fabs(dy[l]), std::fabs(dz[l]))));
        // 2^−k must itself be a normal number: shorter directions (subnormal d) stay a miss.
        if (k <= std::numeric_limits<T>::min_exponent || k >= std::numeric_limits<T>::max_exponent - 1) continue;
        dx[l] = std::ldexp(dx[l], -k), dy[l] = std::ldexp(dy[l], -k), dz[l] = std::ldexp(dz[l], -k);
        scale[l] = std::ldexp(T(1), -k);
        scaled_bounds(lo[l], hi[l], scale[l], lo[l], hi[l]);
    }
    r.d = {B::load_aligned(dx), B::load_aligned(dy), B::load_aligned(dz)};
    r.eps = B::load_aligned(lo), r.tmax = B::load_aligned(hi), r.t_scale = B::load_aligned(scale);
    r.scaled = true;
}

/// Per-packet terms of W rays: d·d, its reciprocal and root, and which lanes are valid rays
/// (active, finite, with a non-zero direction and tmin < tmax — else the lane misses,
/// docs/design.md §5, §14). `tmin`/`tmax` are the interval (the scene's epsilon and +inf by default).
/// Always inlined: called, it would take o and d in memory (the ABI passes no aggregate of
/// three vectors in registers) and read them straight back, once per packet.
template <class T, class Arch>
[[gnu::always_inline]] inline RayLanes<T, Arch> make_lanes(const Batch3<T, Arch>& o, const Batch3<T, Arch>& d,
                                                           Mask<T, Arch> active, Batch<T, Arch> tmin,
                                                           Batch<T, Arch> tmax) noexcept {
    using B = typename Simd<T, Arch>::B;
    const B big(std::numeric_limits<T>::max()), zero(T(0));
    // Member by member: GCC copies a whole Batch3 in 16-byte pieces, and the 32- or 64-byte
    // loads of them that follow would wait on store forwarding; and a braced initializer
    // zero-fills the whole object first (a `rep stos` of ~1 KB per ray on AVX-512).
    RayLanes<T, Arch> r;
    r.o.x = o.x, r.o.y = o.y, r.o.z = o.z, r.d.x = d.x, r.d.y = d.y, r.d.z = d.z;
    r.valid = active, r.eps = tmin, r.tmax = tmax, r.t_scale = B(T(1)), r.scaled = false;
    r.valid = r.valid & (xsimd::abs(o.x) <= big) & (xsimd::abs(o.y) <= big) & (xsimd::abs(o.z) <= big) &
              (xsimd::abs(d.x) <= big) & (xsimd::abs(d.y) <= big) & (xsimd::abs(d.z) <= big) &
              ((d.x != zero) | (d.y != zero) | (d.z != zero)) & (tmin < tmax);
    r.a = dot(d, d);
    const auto normal = (r.a >= B(std::numeric_limits<T>::min())) & (r.a <= big);
    if (xsimd::any(r.valid & !normal)) {
        rescale_lanes(r, r.valid & !normal);
        r.a = dot(r.d, r.d);
    }
    r.valid = r.valid & (r.a >= B(std::numeric_limits<T>::min())) & (r.a <= big);
    r.inv_a = B(T(1)) / r.a;
    r.sqrt_a = xsimd::sqrt(r.a);
    return r;
}

/// The nearest-hit t of each lane in its caller's units: +inf where nothing was committed
/// below tmax (the traversal starts best_t at tmax), then rescale_lanes undone.
template <class T, class Arch>
inline Batch<T, Arch> unscaled(const RayLanes<T, Arch>& r, Batch<T, Arch> t) noexcept {
    t = xsimd::select(t < r.tmax, t, Simd<T, Arch>::inf());
    return r.scaled ? t * r.t_scale : t;
}

/// How a traversal reads an object's scalars into a vector. `Single`: one object, broadcast.
/// `Paired` (16-lane float, 8-ray packets): lanes 2l and 2l+1 hold ray l against objects i and
/// i + 1, so the two adjacent floats are broadcast as one 64-bit value (a load, no ALU work)
/// and a half-full packet still uses the whole zmm. The SoA arrays are padded to an even
/// count with an object that never hits (r² = −inf, zero normal).
template <class T, class Arch, bool Paired>
struct Fetch {
    using B = typename Simd<T, Arch>::B;
    static constexpr std::size_t step = Paired ? 2 : 1;
    static B at(const T* a, std::size_t i) noexcept {
        if constexpr (Paired) {
            static_assert(sizeof(T) == 4, "pairs are two floats in one 64-bit lane");
            double two;
            std::memcpy(&two, a + i, sizeof two);
            return xsimd::bitwise_cast<B>(xsimd::batch<double, Arch>(two));
        } else {
            return B(a[i]);
        }
    }
};

/// Every plane against W rays. Planes are visited after spheres (or after a tile's
/// front-to-back spheres), so ids are not increasing here: ties are broken explicitly.
/// Returns true when an occlusion query may stop.
template <Walk K = Walk{}, class T, class Arch>
inline bool planes_nearest(const PlaneView<T>& pl, const RayLanes<T, Arch>& r, Gather<T, Arch, K.any_hit>& g) noexcept {
    using S = Simd<T, Arch>;
    using G = Fetch<T, Arch, K.paired>;
    for (std::size_t i = 0; i < pl.n; i += G::step) {
        typename S::M ok;
        const Batch3<T, Arch> p{G::at(pl.px, i), G::at(pl.py, i), G::at(pl.pz, i)};
        const Batch3<T, Arch> n{G::at(pl.nx, i), G::at(pl.ny, i), G::at(pl.nz, i)};
        const auto t = plane_hit(r, p, n, r.eps, ok);
        if (g.template add<true>(ok, t, G::at(pl.id, i), r.valid)) return true;
    }
    return false;
}

/// One sphere (or a pair, or W leaf spheres) against the rays of `r`: the solve the variant
/// names (`K.ortho`: the divide-free solve of ortho_solve.hpp). Always inlined: it is the body
/// of every sphere loop, and called it takes the rays and centre through memory (GCC left it a
/// call in the packet traversal, 18 % of a 10^4-sphere packet pass in the call's own code).
template <unsigned F, Walk K, class T, class Arch>
[[gnu::always_inline]] inline Batch<T, Arch> sphere_solve(const RayLanes<T, Arch>& r, const Batch3<T, Arch>& centre, Batch<T, Arch> r2,
                                   Mask<T, Arch>& ok) noexcept {
    ok = r.valid;
    const Batch3<T, Arch> f = r.o - centre;
    if constexpr (K.ortho)
        return ortho_sphere(f, r2, r.eps, ok);
    else if constexpr ((F & kTextbook) != 0)
        return sphere_textbook(r, f, r2, r.eps, ok);
    else
        return sphere_stable(r, f, r2, r.eps, ok);
}

/// Visits all objects for one vector of rays; `g` starts at Gather::start(tmax).
/// Spheres come in id order (per lane), so their commits need no tie-break.
template <unsigned F, Walk K = Walk{}, class T, class Arch>
inline void traverse(const SceneView<T>& s, const RayLanes<T, Arch>& r, Gather<T, Arch, K.any_hit>& g) noexcept {
    using S = Simd<T, Arch>;
    using G = Fetch<T, Arch, K.paired>;
    if constexpr ((F & kSpheres) != 0) {
        const SphereView<T>& sp = s.spheres;
        for (std::size_t i = 0; i < sp.n; i += G::step) {
            typename S::M ok;
            const Batch3<T, Arch> centre{G::at(sp.cx, i), G::at(sp.cy, i), G::at(sp.cz, i)};
            const auto t = sphere_solve<F, K>(r, centre, G::at(sp.r2, i), ok);
            if (xsimd::none(ok)) continue;
            if (g.template add<false>(ok, t, G::at(sp.id, i), r.valid)) return;
        }
    }
    if constexpr ((F & kPlanes) != 0) planes_nearest<K>(s.planes, r, g);
}

}  // namespace
}  // namespace lanecast::detail
