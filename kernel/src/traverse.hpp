#pragma once
// Nearest hit of W rays over a whole scene: every sphere in id order, then every plane.
// Only t and the id travel through the loop; geometry is computed after the reduction.
#include "intersect_plane.hpp"
#include "ortho_solve.hpp"
#include "kernel_set.hpp"

#include <cstring>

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
    RayLanes<T, Arch> r{ox, oy, oz, dx, dy, dz, {}, {}, {}, active};
    const B big(std::numeric_limits<T>::max());
    r.valid = r.valid & (xsimd::abs(ox) <= big) & (xsimd::abs(oy) <= big) & (xsimd::abs(oz) <= big);
    r.a = dx * dx + dy * dy + dz * dz;
    r.valid = r.valid & (r.a >= B(std::numeric_limits<T>::min())) & (r.a <= big);
    r.inv_a = B(T(1)) / r.a;
    r.sqrt_a = xsimd::sqrt(r.a);
    return r;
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
template <class T, class Arch, bool Paired = false>
inline void planes_nearest(const PlaneView<T>& pl, const RayLanes<T, Arch>& r, typename Simd<T, Arch>::B eps,
                           typename Simd<T, Arch>::B& best_t, typename Simd<T, Arch>::B& best_id) noexcept {
    using S = Simd<T, Arch>;
    using G = Fetch<T, Arch, Paired>;
    for (std::size_t i = 0; i < pl.n; i += G::step) {
        typename S::M ok;
        const auto t = plane_hit<T, Arch>(r, G::at(pl.px, i), G::at(pl.py, i), G::at(pl.pz, i), G::at(pl.nx, i),
                                          G::at(pl.ny, i), G::at(pl.nz, i), eps, ok);
        S::template commit<true>(ok, t, G::at(pl.id, i), best_t, best_id);
    }
}

/// Visits all objects for one vector of rays; `best_t`/`best_id` start at +inf/−1.
/// Spheres come in id order (per lane), so their commits need no tie-break. `Ortho`: the rays
/// are orthographic, d = (0, 0, −1), and spheres take the divide-free solve of ortho_solve.hpp.
template <class T, class Arch, unsigned F, bool Paired = false, bool Ortho = false>
inline void traverse(const SceneView<T>& s, const RayLanes<T, Arch>& r,
                     typename Simd<T, Arch>::B& best_t, typename Simd<T, Arch>::B& best_id) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    using G = Fetch<T, Arch, Paired>;
    const B eps(s.epsilon);
    if constexpr ((F & kSpheres) != 0) {
        const SphereView<T>& sp = s.spheres;
        for (std::size_t i = 0; i < sp.n; i += G::step) {
            typename S::M ok = r.valid;
            B t;
            if constexpr (Ortho)
                t = ortho_sphere<T, Arch>(r.ox - G::at(sp.cx, i), r.oy - G::at(sp.cy, i), r.oz - G::at(sp.cz, i),
                                          G::at(sp.r2, i), eps, ok);
            else if constexpr ((F & kTextbook) != 0)
                t = sphere_textbook<T, Arch>(r, G::at(sp.cx, i), G::at(sp.cy, i), G::at(sp.cz, i), G::at(sp.r2, i), eps, ok);
            else
                t = sphere_stable<T, Arch>(r, G::at(sp.cx, i), G::at(sp.cy, i), G::at(sp.cz, i), G::at(sp.r2, i), eps, ok);
            if (xsimd::none(ok)) continue;
            S::template commit<false>(ok, t, G::at(sp.id, i), best_t, best_id);
        }
    }
    if constexpr ((F & kPlanes) != 0) planes_nearest<T, Arch, Paired>(s.planes, r, eps, best_t, best_id);
}

}  // namespace
}  // namespace lanecast::detail
