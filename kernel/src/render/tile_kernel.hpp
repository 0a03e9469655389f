#pragma once
// The orthographic renderer's inner loop: one 8-column screen tile of rays o = (x, y, zw),
// d = (0, 0, −1), a vector of pixels at a time (tile_vectors.hpp). Planes come first (they
// bound every lane early), then the tile's spheres front to back; the loop stops once every
// lane's hit is nearer than the next sphere's lower bound fz − r (√Δ ≤ r in rounded arithmetic
// too, since Δ ≤ fl(r²) and sqrt(fl(r²)) = r).
#include "render/ortho/ortho_tile.hpp"
#include "render/tile_vectors.hpp"

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// `Binned`: the tile's spheres are front to back, so the loop stops once every lane's hit is
/// nearer than the next lower bound, and it skips spheres whose disk misses the vector's rows.
template <class T, class Arch, bool Planes, bool Binned>
void ortho_tile_kernel(const OrthoTile<T>& tl) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    using V = TileVectors<T, Arch>;
    const B eps(tl.epsilon), zw(tl.zw), zero(T(0)), minus_one(T(-1)), no_id = S::no_id();
    using C = OrthoColumns;
    const T* const* const s = tl.spheres.value;
    const V tv(tl.xs, tl.c0, tl.w);
    for (int r = 0; r < tl.h; r += V::BH) {
        const B yv = tv.y(tl.ys, tl.r0, r);
        for (int k = 0; k < V::NSUB; ++k) {
            const unsigned bits = tv.bits(k, r, tl.h);
            const typename S::M active = tv.active(bits);
            B best_t = V::first_t(bits, active), best_id = no_id;
            if constexpr (Planes) {
                const RayLanes<T, Arch> ray{{tv.x[k], yv, zw}, {zero, zero, minus_one}, B(T(1)), B(T(1)), B(T(1)),
                                            active, eps, S::inf(), B(T(1)), false};
                Gather<T, Arch, false> g{best_t, best_id, active};
                planes_nearest(tl.planes, ray, g);
                best_t = g.t, best_id = g.id;
            }
            const int row_lo = tl.r0 + r, row_hi = row_lo + V::BH - 1;
            for (std::size_t i = 0; i < tl.spheres.n; ++i) {
                if constexpr (Binned) {
                    if (xsimd::all(best_t < B(s[C::lower][i]))) break;
                    if (row_hi < tl.spheres.row0[i] || row_lo > tl.spheres.row1[i]) continue;
                }
                typename S::M ok = active;
                const Batch3<T, Arch> f{tv.x[k] - B(s[C::cx][i]), yv - B(s[C::cy][i]), B(s[C::fz][i])};
                const B t = ortho_sphere(f, B(s[C::r2][i]), eps, ok);
                if (xsimd::none(ok)) continue;
                S::template commit<true>(ok, t, B(s[C::id][i]), best_t, best_id);
            }
            store_block(tl, r, k * V::BW, bits, best_t, best_id);
        }
    }
}

}  // namespace
}  // namespace lanecast::detail
