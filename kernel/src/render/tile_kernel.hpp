#pragma once
// The renderer's inner loop: one 8-column screen tile of orthographic rays. A vector covers
// W pixels — 2 rows × 8 columns for 16-lane float on AVX-512 (the whole register), one row for
// 8 lanes, part of a row for fewer — so an 8-ray packet never leaves half the unit idle.
// Planes come first (they bound every lane early), then the tile's spheres front to back;
// the loop stops once every lane's hit is nearer than the next sphere's lower bound
// fz − r (√Δ ≤ r in rounded arithmetic too, since Δ ≤ fl(r²) and sqrt(fl(r²)) = r).
#include "query/traverse.hpp"
#include "render/ortho/ortho_tile.hpp"
#include "render/tile_shape.hpp"
#include "render/wide_byte_store.hpp"

#include <cstring>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Writes one vector's lanes (`bits`) to the frame: lane l is pixel (r0 + r + l / BW,
/// c0 + c + l % BW). Runs of 8 contiguous pixels are written with plain loops the compiler
/// vectorizes (widening float t to double).
template <class T, class Arch>
inline void store_block(const OrthoTile<T>& tl, int r, int c, unsigned bits, Batch<T, Arch> t,
                        Batch<T, Arch> id) noexcept {
    constexpr int W = Simd<T, Arch>::W;
    constexpr int BW = VectorShape<W>::cols;
    alignas(64) T ts[W];
    alignas(64) std::int32_t ids[W];
    t.store_aligned(ts);
    store_ids(id, ids);
    // Locals: the byte stores below may alias anything, so fields read through `tl` would be
    // reloaded after every store.
    double* const t_out = tl.t_out;
    std::int32_t* const id_out = tl.id_out;
    const std::uint8_t* const palette = tl.palette8;
    std::uint8_t* const rgb8 = tl.rgb8_out;
    bool bytes_done = false;
    if constexpr (WideByteStore<Arch>::available && W == 16) {
        if (rgb8 != nullptr && bits == 0xFFFFu) {
            const int y = tl.r0 + r, x = tl.c0 + c;
            std::uint8_t* row0 = rgb8 + (std::size_t(tl.vres - 1 - y) * std::size_t(tl.hres) + std::size_t(x)) * 3;
            WideByteStore<Arch>::two_rows(palette, ids, row0, row0 - std::size_t(tl.hres) * 3);
            bytes_done = true;
        }
    }
    for (int row = 0; row < W / BW; ++row) {
        const unsigned run = (bits >> (row * BW)) & ((1u << BW) - 1u);
        if (run == 0) continue;
        const int y = tl.r0 + r + row, x = tl.c0 + c;
        const std::size_t px = std::size_t(y) * std::size_t(tl.hres) + std::size_t(x);
        const std::int32_t* lane_id = ids + row * BW;
        const bool whole = run == (1u << BW) - 1u;
        if (t_out != nullptr) {
            if (whole)
                for (int l = 0; l < BW; ++l) t_out[px + std::size_t(l)] = double(ts[row * BW + l]);
            else
                for (int l = 0; l < BW; ++l)
                    if ((run >> l) & 1u) t_out[px + std::size_t(l)] = double(ts[row * BW + l]);
        }
        if (id_out != nullptr)
            for (int l = 0; l < BW; ++l)
                if ((run >> l) & 1u) id_out[px + std::size_t(l)] = lane_id[l];
        if (rgb8 != nullptr && !bytes_done) {
            std::uint8_t* dst = rgb8 + (std::size_t(tl.vres - 1 - y) * std::size_t(tl.hres) + std::size_t(x)) * 3;
            // palette has 4 bytes per entry (the 4th is padding): a whole run is written with
            // overlapping 4-byte stores, each overwritten by the next pixel's, the last with 3.
            if (whole) {
                for (int l = 0; l + 1 < BW; ++l) std::memcpy(dst + 3 * l, palette + 4 * (lane_id[l] + 1), 4);
                std::memcpy(dst + 3 * (BW - 1), palette + 4 * (lane_id[BW - 1] + 1), 3);
            } else {
                for (int l = 0; l < BW; ++l)
                    if ((run >> l) & 1u) std::memcpy(dst + 3 * l, palette + 4 * (lane_id[l] + 1), 3);
            }
        }
    }
}

/// The x of each lane of a tile's NSUB vectors per row (lane l: column c0 + k·BW + l % BW, from
/// `xs`, padded to whole tiles of kTileCols columns) and which of those columns exist (c < w).
template <class T, class Arch>
inline void tile_columns(const T* xs, int c0, int w, Batch<T, Arch>* xv, unsigned* colbits) noexcept {
    using B = typename Simd<T, Arch>::B;
    constexpr int W = Simd<T, Arch>::W;
    constexpr int BW = VectorShape<W>::cols;
    for (int k = 0; k < VectorShape<W>::per_tile_row; ++k) {
        alignas(64) T xa[W];
        colbits[k] = 0;
        for (int l = 0; l < W; ++l) {
            const int c = k * BW + l % BW;
            xa[l] = xs[c0 + c];
            if (c < w) colbits[k] |= 1u << l;
        }
        xv[k] = B::load_aligned(xa);
    }
}

/// `Binned`: the tile's spheres are front to back, so the loop stops once every lane's hit is
/// nearer than the next lower bound, and it skips spheres whose disk misses the vector's rows.
template <class T, class Arch, bool Planes, bool Binned>
void ortho_tile_kernel(const OrthoTile<T>& tl) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    using M = typename S::M;
    constexpr int W = S::W;
    constexpr int BW = VectorShape<W>::cols;
    constexpr int BH = VectorShape<W>::rows;
    constexpr int NSUB = VectorShape<W>::per_tile_row;
    constexpr unsigned kFull = (1u << W) - 1u;
    const B eps(tl.epsilon), zw(tl.zw), zero(T(0)), minus_one(T(-1)), no_id = S::no_id();

    // Per tile: the x of each lane and which columns exist; rows only change y.
    B xv[NSUB];
    unsigned colbits[NSUB];
    tile_columns(tl.xs, tl.c0, tl.w, xv, colbits);
    const M upper = S::lanes(BH > 1 ? ~0u << BW : 0u, 0);  // lanes of a vector's second row
    const M all = S::lanes(~0u, 0);
    for (int r = 0; r < tl.h; r += BH) {
        const bool second_row = BH > 1 && r + 1 < tl.h;
        const B yv = BH > 1 ? xsimd::select(upper, B(tl.ys[tl.r0 + r + 1]), B(tl.ys[tl.r0 + r])) : B(tl.ys[tl.r0 + r]);
        const unsigned rowbits = BH == 1 || second_row ? ~0u : (1u << BW) - 1u;
        for (int k = 0; k < NSUB; ++k) {
            const unsigned bits = colbits[k] & rowbits & kFull;
            const bool full = bits == kFull;
            const M active = full ? all : S::lanes(bits, 0);
            // Inactive lanes start at −inf: they never commit and never hold up the early exit.
            B best_t = full ? S::inf() : xsimd::select(active, S::inf(), -S::inf()), best_id = no_id;
            if constexpr (Planes) {
                const RayLanes<T, Arch> ray{{xv[k], yv, zw}, {zero, zero, minus_one}, B(T(1)), B(T(1)), B(T(1)),
                                            active, eps, S::inf(), B(T(1)), false};
                Gather<T, Arch, false> g{best_t, best_id, active};
                planes_nearest(tl.planes, ray, g);
                best_t = g.t, best_id = g.id;
            }
            const int row_lo = tl.r0 + r, row_hi = row_lo + BH - 1;
            for (std::size_t i = 0; i < tl.ns; ++i) {
                if constexpr (Binned) {
                    if (xsimd::all(best_t < B(tl.lower[i]))) break;
                    if (row_hi < tl.row0[i] || row_lo > tl.row1[i]) continue;
                }
                M ok = active;
                const Batch3<T, Arch> f{xv[k] - B(tl.cx[i]), yv - B(tl.cy[i]), B(tl.fz[i])};
                const B t = ortho_sphere(f, B(tl.r2[i]), eps, ok);
                if (xsimd::none(ok)) continue;
                S::template commit<true>(ok, t, B(tl.id[i]), best_t, best_id);
            }
            store_block(tl, r, k * BW, bits, best_t, best_id);
        }
    }
}

}  // namespace
}  // namespace lanecast::detail
