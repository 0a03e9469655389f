#pragma once
// What both cameras' tile kernels do around their own rays and sphere loop (docs/design.md §10,
// §13): cut an 8-column tile into W-lane vectors of pixels (tile_shape.hpp) and write a
// vector's answers to the frame. A vector covers W pixels — 2 rows × 8 columns for 16-lane
// float on AVX-512 (the whole register), one row for 8 lanes, part of a row for fewer — so an
// 8-ray packet never leaves half the unit idle.
#include "query/traverse.hpp"
#include "render/tile_shape.hpp"
#include "render/wide_byte_store.hpp"

#include <cstring>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Where a tile's answers go: its corner in the frame and the frame-wide outputs (hit_targets.hpp).
struct TileFrame {
    int hres, vres, c0, r0;
    double* t_out;
    std::int32_t* id_out;
    const std::uint8_t* palette8;
    std::uint8_t* rgb8_out;
};

/// A tile's TileFrame. The pinhole kernel stores through this local copy: the byte stores
/// cannot alias a local whose address never escapes, so its fields (and the row pointers made
/// from them) stay in registers. The orthographic kernel stores through its tile: the copy
/// saves it instructions on AVX2 but measured 2–6 % slower on AVX-512.
template <class Tile>
[[nodiscard]] inline TileFrame frame_of(const Tile& tl) noexcept {
    return {tl.hres, tl.vres, tl.c0, tl.r0, tl.t_out, tl.id_out, tl.palette8, tl.rgb8_out};
}

/// Writes one vector's lanes (`bits`) to the frame of `tl` (a TileFrame, or a tile or anything
/// else with its fields): lane l is pixel (r0 + r + l / BW, c0 + c + l % BW). Runs of 8
/// contiguous pixels are written with plain loops the compiler vectorizes (widening float t to
/// double).
template <class Tile, class T, class Arch>
inline void store_block(const Tile& tl, int r, int c, unsigned bits, Batch<T, Arch> t, Batch<T, Arch> id) noexcept {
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

/// A tile's W-lane vectors of pixels, each BH rows × BW columns, NSUB across a tile row
/// (VectorShape): per tile, the x of each lane and which columns exist; per tile row, y and
/// which rows exist. The kernels keep their own loops over rows r (step BH) and vectors k and
/// ask this for each vector's lanes: a loop handed to a shared function as a lambda changed
/// what GCC inlined and unrolled around it, and the kernels' speed with it, either way.
template <class T, class Arch>
struct TileVectors {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    using M = typename S::M;
    static constexpr int W = S::W, BW = VectorShape<W>::cols, BH = VectorShape<W>::rows;
    static constexpr int NSUB = VectorShape<W>::per_tile_row;
    static constexpr unsigned kFull = (1u << W) - 1u;

    B x[NSUB];               ///< vector k's lanes' x
    unsigned colbits[NSUB];  ///< vector k's lanes whose columns are in the tile
    M upper = S::lanes(BH > 1 ? ~0u << BW : 0u, 0);  ///< lanes of a vector's second row
    M all = S::lanes(~0u, 0);

    /// The tile of columns [c0, c0 + w), w ≤ kTileCols, x from xs (padded to whole tiles).
    TileVectors(const T* xs, int c0, int w) noexcept { tile_columns(xs, c0, w, x, colbits); }

    /// The y of the lanes of tile row r's vectors: ys[r0 + r], and ys[r0 + r + 1] in the upper
    /// lanes when BH = 2 (ys padded to whole tiles, so that row always exists).
    [[nodiscard]] B y(const T* ys, int r0, int r) const noexcept {
        return BH > 1 ? xsimd::select(upper, B(ys[r0 + r + 1]), B(ys[r0 + r])) : B(ys[r0 + r]);
    }
    /// Which lanes of vector k in tile row r are pixels of a tile h rows high.
    [[nodiscard]] unsigned bits(int k, int r, int h) const noexcept {
        const unsigned rowbits = BH == 1 || r + 1 < h ? ~0u : (1u << BW) - 1u;
        return colbits[k] & rowbits & kFull;
    }
    /// `bits` as a mask.
    [[nodiscard]] M active(unsigned bits) const noexcept { return bits == kFull ? all : S::lanes(bits, 0); }
    /// The nearest t a lane starts from: +inf, or −inf on inactive lanes, which then never
    /// commit and never hold up the early exit.
    [[nodiscard]] static B first_t(unsigned bits, M active) noexcept {
        return bits == kFull ? S::inf() : xsimd::select(active, S::inf(), -S::inf());
    }
};

}  // namespace
}  // namespace lanecast::detail
