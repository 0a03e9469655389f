#pragma once
// The renderer's inner loop: one 8-column screen tile of orthographic rays. A vector covers
// W pixels — 2 rows × 8 columns for 16-lane float on AVX-512 (the whole register), one row for
// 8 lanes, part of a row for fewer — so an 8-ray packet never leaves half the unit idle.
// Planes come first (they bound every lane early), then the tile's spheres front to back;
// the loop stops once every lane's hit is nearer than the next sphere's lower bound
// fz − r (√Δ ≤ r in rounded arithmetic too, since Δ ≤ fl(r²) and sqrt(fl(r²)) = r).
#include "ortho_solve.hpp"

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

template <class T, class Arch, bool Planes>
void ortho_tile_kernel(const OrthoTile<T>& tl) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    using M = typename S::M;
    constexpr int W = S::W;
    constexpr int BW = W >= 8 ? 8 : W;  // columns per vector
    constexpr int BH = W / BW;          // rows per vector
    constexpr int NSUB = 8 / BW;        // vectors per tile row
    const B eps(tl.epsilon), zw(tl.zw), zero(T(0)), minus_one(T(-1));

    B xv[NSUB];
    unsigned colbits[NSUB];
    for (int k = 0; k < NSUB; ++k) {
        alignas(64) T xa[W];
        colbits[k] = 0;
        for (int l = 0; l < W; ++l) {
            const int c = k * BW + l % BW;
            xa[l] = tl.xs[tl.c0 + c];  // xs is padded to a multiple of 8 columns
            if (c < tl.w) colbits[k] |= 1u << l;
        }
        xv[k] = B::load_aligned(xa);
    }
    for (int r = 0; r < tl.h; r += BH) {
        alignas(64) T ya[W];
        unsigned rowbits = 0;
        for (int l = 0; l < W; ++l) {
            const int row = r + l / BW;
            ya[l] = tl.ys[tl.r0 + row];  // ys is padded to a multiple of the tile height
            if (row < tl.h) rowbits |= 1u << l;
        }
        const B yv = B::load_aligned(ya);
        for (int k = 0; k < NSUB; ++k) {
            const unsigned bits = colbits[k] & rowbits;
            const M active = S::lanes(bits, 0);
            // Inactive lanes start at −inf: they never commit and never hold up the early exit.
            B best_t = xsimd::select(active, S::inf(), -S::inf()), best_id = minus_one;
            if constexpr (Planes) {
                const RayLanes<T, Arch> ray{xv[k], yv, zw, zero, zero, minus_one, B(T(1)), B(T(1)), active};
                planes_nearest<T, Arch>(tl.planes, ray, eps, best_t, best_id);
            }
            for (std::size_t i = 0; i < tl.ns; ++i) {
                if (tl.early_exit && xsimd::all(best_t < B(tl.lower[i]))) break;
                M ok = active;
                const B t = ortho_sphere<T, Arch>(xv[k] - B(tl.cx[i]), yv - B(tl.cy[i]), B(tl.fz[i]), tl.r2[i], eps, ok);
                if (xsimd::none(ok)) continue;
                S::template commit<true>(ok, t, B(tl.id[i]), best_t, best_id);
            }
            alignas(64) T ts[W], ids[W];
            best_t.store_aligned(ts);
            best_id.store_aligned(ids);
            for (int l = 0; l < W; ++l) {
                if (((bits >> l) & 1u) == 0) continue;
                const std::size_t px = std::size_t(tl.r0 + r + l / BW) * std::size_t(tl.hres) +
                                       std::size_t(tl.c0 + k * BW + l % BW);
                tl.t_out[px] = double(ts[l]);
                tl.id_out[px] = std::int32_t(ids[l]);
            }
        }
    }
}

}  // namespace
}  // namespace lanecast::detail
