#pragma once
// The culled render's tiles (docs/design.md §10, §13): a region's pixels, 8 × 8 per tile, each
// tile keeping its pixels' nearest t and id and the farthest of them (a hierarchical depth
// bound, Greene et al. 1993, "Hierarchical Z-buffer visibility"). A tile solves the spheres a
// leaf hands it with the binned tile kernels' rays and solves, operation for operation, so the
// answers equal the unbinned render's bit for bit: nearest t, the lower id on an exact tie,
// whatever order the tree gives.
#include "common/set_bits.hpp"
#include "render/cull/node_project.hpp"
#include "render/pinhole/pinhole_kernel.hpp"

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
    /// Renews vector j's bound (after its t changed); update_far then renews the tile's.
    void update_vector(int k, int j) noexcept {
        alignas(64) T lanes[W];  // xsimd 8.1 has no horizontal max
        t[k][j].store_aligned(lanes);
        T top = lanes[0];
        for (int l = 1; l < W; ++l) top = std::max(top, lanes[l]);
        far_v[k][j] = top;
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

/// A leaf's spheres as the tile solve reads them: pinhole f = e − c and c = |f|² − r² (the
/// pinhole kernel's per-view terms), orthographic cx, cy and fz = zw − cz (f0, f1, f2; c unused),
/// and a lower bound of its roots.
template <class T>
struct LeafSpheres {
    T f0[32], f1[32], f2[32], c[32], r2[32], id[32], lower[32];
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

/// Solves, for each vector j of tile k, the leaf spheres `mask[j]` (those whose pixels reach its
/// rows and whose bound is not beyond its own), then renews the bounds.
template <class T, class Arch, bool Pinhole>
void solve_tile(const CullView<T>& v, const LeafSpheres<T>& ls, const unsigned* mask, CullRegion<T, Arch>& g, int k) noexcept {
    using R = CullRegion<T, Arch>;
    using S = Simd<T, Arch>;
    using B = typename S::B;
    using M = typename S::M;
    const B eps(v.epsilon);
    for (int j = 0; j < R::TV; ++j) {
        if (mask[j] == 0) continue;
        const VectorRays<T, Arch>& vr = g.ray[k][j];
        const RayLanes<T, Arch> ray{{B(v.basis.ex), B(v.basis.ey), B(v.basis.ez)}, vr.d, vr.a, vr.inv_a, vr.sqrt_a,
                                    vr.valid, eps, S::inf(), B(T(1)), false};
        B best_t = g.t[k][j], best_id = g.id[k][j];
        for (const int s : set_bits(mask[j])) {
            if (xsimd::all(best_t < B(ls.lower[s]))) continue;  // an earlier sphere of the leaf hid it
            M ok = vr.valid;
            B t;
            if constexpr (Pinhole) {
                t = pinhole_sphere(ray, Batch3<T, Arch>{B(ls.f0[s]), B(ls.f1[s]), B(ls.f2[s])}, B(ls.c[s]), B(ls.r2[s]), ok);
            } else {
                t = ortho_sphere(Batch3<T, Arch>{vr.d.x - B(ls.f0[s]), vr.d.y - B(ls.f1[s]), B(ls.f2[s])}, B(ls.r2[s]), eps, ok);
            }
            if (xsimd::none(ok)) continue;
            S::template commit<true>(ok, t, B(ls.id[s]), best_t, best_id);
        }
        g.t[k][j] = best_t, g.id[k][j] = best_id;
        g.update_vector(k, j);
    }
    g.update_far(k);
}

}  // namespace
}  // namespace lanecast::detail
