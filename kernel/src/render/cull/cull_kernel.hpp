#pragma once
// The culled render's tiles (docs/design.md §10, §13): a region's pixels, 8 × 8 per tile, each
// tile keeping its pixels' nearest t and id and the farthest of them (a hierarchical depth
// bound, Greene et al. 1993, "Hierarchical Z-buffer visibility"), and its vectors' rays, made
// as the binned tile kernels make them, operation for operation, so that the leaves' solves
// (cull_leaf.hpp) give the unbinned render's answers bit for bit.
#include "common/set_bits.hpp"
#include "render/cull/node_project.hpp"
#include "render/pinhole/pinhole_kernel.hpp"

#include <immintrin.h>

#include <type_traits>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// One vector's rays: pinhole directions and the terms make_lanes derives from them (no lane is
/// ever rescaled: the directions are unit vectors), or orthographic origins x, y.
template <class T, class Arch>
struct VectorRays {
    Batch3<T, Arch> d;
    Batch<T, Arch> a, inv_a, sqrt_a;
    Mask<T, Arch> valid;
};

/// A region's pixels, tile k = row·kCullRegionTiles + column: per vector its rays, nearest t
/// and id and which lanes are pixels; per tile its farthest t (lanes that are not pixels hold −inf).
template <class T, class Arch>
struct CullRegion {
    using S = Simd<T, Arch>;
    static constexpr int W = S::W, BW = VectorShape<W>::cols, BH = VectorShape<W>::rows;
    static constexpr int NSUB = VectorShape<W>::per_tile_row;
    static constexpr int TV = kCullTileRows / BH * NSUB;  ///< vectors per tile
    static constexpr int K = kCullRegionTiles * kCullRegionTiles;
    VectorRays<T, Arch> ray[K][TV];
    typename S::B t[K][TV], id[K][TV];
    unsigned bits[K][TV];
    T far_v[K][TV];  ///< per vector its farthest t
    T far[K];        ///< per tile the farthest of its vectors
    int tx0, ty0, nx, ny;  ///< the first tile (frame tiles), and the tiles across and up

    /// The farthest bound over tiles [x0, x1] × [y0, y1] (region tiles).
    [[nodiscard]] T far_over(int x0, int x1, int y0, int y1) const noexcept {
        T m = -std::numeric_limits<T>::infinity();
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) m = std::max(m, far[y * kCullRegionTiles + x]);
        return m;
    }
    /// Vector (k, j) holding region pixel (x, y).
    static void vector_at(int x, int y, int& k, int& j) noexcept {
        k = (y / kCullTileRows) * kCullRegionTiles + x / kCullTileCols;
        j = (y % kCullTileRows / BH) * NSUB + x % kCullTileCols / BW;
    }
    /// The farthest bound over the vectors that hold region pixels [c0, c1] × [r0, r1].
    [[nodiscard]] T far_pixels(int c0, int c1, int r0, int r1) const noexcept {
        T m = -std::numeric_limits<T>::infinity();
        for (int y = r0 / BH * BH; y <= r1; y += BH)
            for (int x = c0 / BW * BW; x <= c1; x += BW) {
                int k, j;
                vector_at(x, y, k, j);
                m = std::max(m, far_v[k][j]);
            }
        return m;
    }
    /// Renews vector j's bound (after its t changed); update_far then renews the tile's.
    void update_vector(int k, int j) noexcept {
        if constexpr (std::is_same_v<Arch, xsimd::avx512bw>) {  // xsimd 8.1 has no horizontal max
            if constexpr (sizeof(T) == sizeof(float)) far_v[k][j] = _mm512_reduce_max_ps(t[k][j]);
            else far_v[k][j] = _mm512_reduce_max_pd(t[k][j]);
        } else {
            alignas(64) T lanes[W];
            t[k][j].store_aligned(lanes);
            T top = lanes[0];
            for (int l = 1; l < W; ++l) top = std::max(top, lanes[l]);
            far_v[k][j] = top;
        }
    }
    void update_far(int k) noexcept {
        T top = far_v[k][0];
        for (int j = 1; j < TV; ++j) top = std::max(top, far_v[k][j]);
        far[k] = top;
    }
    /// Vector j's first pixel row and column within tile k.
    [[nodiscard]] int row_of(int k, int j) const noexcept { return (ty0 + k / kCullRegionTiles) * kCullTileRows + (j / NSUB) * BH; }
    [[nodiscard]] int col_of(int k, int j) const noexcept { return (tx0 + k % kCullRegionTiles) * kCullTileCols + (j % NSUB) * BW; }
};

/// The rays of tile k's vectors (lane l of vector j: pixel row row_of + l / BW, column col_of +
/// l % BW), exactly as the binned tile kernels make them, and the planes' hits.
template <class T, class Arch, bool Pinhole, bool Planes>
void setup_tile(const CullView<T>& v, CullRegion<T, Arch>& g, int k) noexcept {
    using R = CullRegion<T, Arch>;
    using S = Simd<T, Arch>;
    using B = typename S::B;
    constexpr int W = R::W, BW = R::BW;
    for (int j = 0; j < R::TV; ++j) {
        const int r = g.row_of(k, j), cb = g.col_of(k, j);
        alignas(64) T xa[W], ya[W];
        unsigned bits = 0;
        for (int l = 0; l < W; ++l) {
            const int row = r + l / BW, col = cb + l % BW;
            xa[l] = v.xs[col], ya[l] = v.ys[row];
            if (row < v.vres && col < v.hres) bits |= 1u << l;
        }
        const B x = B::load_aligned(xa), y = B::load_aligned(ya);
        const auto active = S::lanes(bits, 0);
        RayLanes<T, Arch> ray;
        if constexpr (Pinhole) {
            const PinholeBasis<T>& b = v.basis;
            // D = (x u + y v) − d w, normalized by 1/√(D·D): pinhole_ray's operations.
            const B dx = (x * B(b.ux) + y * B(b.vx)) - B(b.dwx);
            const B dy = (x * B(b.uy) + y * B(b.vy)) - B(b.dwy);
            const B dz = (x * B(b.uz) + y * B(b.vz)) - B(b.dwz);
            const B inv = B(T(1)) / xsimd::sqrt((dx * dx + dy * dy) + dz * dz);
            ray = make_lanes(Batch3<T, Arch>{B(b.ex), B(b.ey), B(b.ez)}, {dx * inv, dy * inv, dz * inv}, active,
                             B(v.epsilon), S::inf());
            g.ray[k][j] = VectorRays<T, Arch>{ray.d, ray.a, ray.inv_a, ray.sqrt_a, ray.valid};
        } else {
            ray = RayLanes<T, Arch>{{x, y, B(v.zw)}, {B(T(0)), B(T(0)), B(T(-1))}, B(T(1)), B(T(1)), B(T(1)),
                                    active, B(v.epsilon), S::inf(), B(T(1)), false};
            g.ray[k][j] = VectorRays<T, Arch>{{x, y, B(v.zw)}, B(T(1)), B(T(1)), B(T(1)), active};
        }
        g.bits[k][j] = bits;
        // Lanes that are not pixels start at −inf: they never commit and never hold up the bound.
        g.t[k][j] = xsimd::select(active, S::inf(), -S::inf()), g.id[k][j] = S::no_id();
        if constexpr (Planes) {  // first: a plane bounds every pixel behind it from the start
            Gather<T, Arch, false> h{g.t[k][j], g.id[k][j], active};
            planes_nearest(v.planes, ray, h);
            g.t[k][j] = h.t, g.id[k][j] = h.id;
        }
        g.update_vector(k, j);
    }
    g.update_far(k);
}

/// Region tiles [x0, x1] × [y0, y1].
struct TileSpan {
    std::uint8_t x0, x1, y0, y1;
};

/// The region tiles a pixel rectangle reaches (empty: x0 > x1 or y0 > y1).
template <class T, class Arch>
TileSpan span_of(const CullRegion<T, Arch>& g, int c0, int c1, int r0, int r1) noexcept {
    const int x0 = std::max(c0 / kCullTileCols - g.tx0, 0), x1 = std::min(c1 / kCullTileCols - g.tx0, g.nx - 1);
    const int y0 = std::max(r0 / kCullTileRows - g.ty0, 0), y1 = std::min(r1 / kCullTileRows - g.ty0, g.ny - 1);
    if (x0 > x1 || y0 > y1) return {1, 0, 1, 0};
    return {std::uint8_t(x0), std::uint8_t(x1), std::uint8_t(y0), std::uint8_t(y1)};
}

}  // namespace
}  // namespace lanecast::detail
