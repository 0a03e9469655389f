#pragma once
// A BVH leaf in a culled render (docs/design.md §10 "Views at scale"): its spheres' solve terms
// and bounds, W at a time; the test of all of them against each pixel vector of a tile it reaches
// (frustum planes or origin rectangle, and the vector's depth bound); the solve of those that
// pass with the tile kernels' own solves.
#include "render/cull/cull_kernel.hpp"

#include <atomic>
#include <bit>
#include <cassert>
#include <cstdint>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// A leaf's spheres as the tiles read them, padded to whole vectors: pinhole f = e − c and
/// c = |f|² − r² (the pinhole kernel's per-view terms), orthographic cx, cy and fz = zw − cz
/// (f0, f1, f2; c unused); r², id; `reach`, the distance from a ray within which the solve can
/// accept it (pinhole: from the centre to the ray's line; orthographic: from the centre's x or y
/// to the ray's), and `lower`, below every root.
template <class T>
struct LeafSpheres {
    alignas(64) T f0[32], f1[32], f2[32], c[32], r[32], r2[32], id[32], reach[32], lower[32];
    unsigned valid;  ///< which entries are spheres (r² > 0: the padding sphere never is)
};

/// The leaf spheres that may hit some ray of a band of the region — `cols` true: the column
/// band `shape` (col_shape), else the row band (row_shape) — and, for a row band, have a root
/// bound not beyond `far`, as bits: one vector test per W spheres. Pinhole: the sphere, widened
/// by its reach (which covers the test's own rounding), meets both planes' half-spaces;
/// orthographic: its centre lies within reach of the origins' interval.
template <class T, class Arch, bool Pinhole>
unsigned band_mask(const LeafSpheres<T>& ls, int count, const T* shape, bool cols, T far) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    unsigned out = 0;
    for (int s0 = 0; s0 < count; s0 += S::W) {
        const B f0 = B::load_aligned(ls.f0 + s0), f1 = B::load_aligned(ls.f1 + s0), f2 = B::load_aligned(ls.f2 + s0);
        const B reach = B::load_aligned(ls.reach + s0);
        auto ok = cols ? S::lanes(~0u, 0) : B::load_aligned(ls.lower + s0) <= B(far);
        if constexpr (Pinhole) {
            for (const T* n : {shape, shape + 3}) ok = ok & (((B(n[0]) * f0 + B(n[1]) * f1) + B(n[2]) * f2) <= reach);
        } else {
            const B at = cols ? f0 : f1;
            ok = ok & (at - reach <= B(shape[1])) & (at + reach >= B(shape[0]));
        }
        out |= S::bits(ok) << s0;
    }
    return out & ls.valid;
}

/// Solves, for each vector of tile k, the leaf spheres that pass both its bands' tests, nearest root first
/// by no order at all (commit keeps the nearest t and, on a tie, the lower id), then renews the
/// bounds. Returns the spheres solved for some vector.
template <class T, class Arch, bool Pinhole>
unsigned solve_tile(const CullView<T>& v, const LeafSpheres<T>& ls, int count, CullRegion<T, Arch>& g, int k) noexcept {
    using R = CullRegion<T, Arch>;
    using S = Simd<T, Arch>;
    using B = typename S::B;
    using M = typename S::M;
    const B eps(v.epsilon);
    // The column bands are shared by the tile's rows of vectors: tested once per tile.
    unsigned cols[R::NSUB];
    for (int c = 0; c < R::NSUB; ++c)
        cols[c] = band_mask<T, Arch, Pinhole>(ls, count, g.col_shape[(g.col_of(k, c) - g.tx0 * kCullTileCols) / R::BW], true, T(0));
    unsigned any = 0;
    bool changed = false;
    for (int j = 0; j < R::TV; ++j) {
        if (g.bits[k][j] == 0 || cols[j % R::NSUB] == 0) continue;
        const T* rows = g.row_shape[(g.row_of(k, j) - g.ty0 * kCullTileRows) / R::BH];
        const unsigned mask = cols[j % R::NSUB] & band_mask<T, Arch, Pinhole>(ls, count, rows, false, g.far_v[k][j]);
        if (mask == 0) continue;
        any |= mask;
        const VectorRays<T, Arch>& vr = g.ray[k][j];
        const RayLanes<T, Arch> ray{{B(v.basis.ex), B(v.basis.ey), B(v.basis.ez)}, vr.d, vr.a, vr.inv_a, vr.sqrt_a,
                                    vr.valid, eps, S::inf(), B(T(1)), false};
        B best_t = g.t[k][j], best_id = g.id[k][j];
        bool hit = false;
        for (const int s : set_bits(mask)) {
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
            hit = true;
        }
        if (!hit) continue;
        g.t[k][j] = best_t, g.id[k][j] = best_id;
        g.update_vector(k, j);
        changed = true;
    }
    if (changed) g.update_far(k);
    return any;
}

/// Leaf spheres [first, first + count) as the tiles read them (LeafSpheres), `reach` and
/// `lower` computed W at a time: pinhole, reach = r + 40u(|f| + r) + 4u(|fx| + |fy| + |fz|)
/// (sphere_pixels' widening of r, plus the plane test's own rounding) and lower = root_floor's
/// bound with 24u margins (its 16u, plus evaluating it in T); orthographic, reach = disk_pixels'
/// r + 32u(extent), as 40u here for the rounding of the test, and lower = fz − r (the tile
/// kernel's bound: √Δ ≤ r in rounded arithmetic too).
template <class T, class Arch, bool Pinhole>
void leaf_spheres(const CullView<T>& v, std::uint32_t first, int count, LeafSpheres<T>& ls) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    assert(count <= 32 - S::W);  // leaves hold at most one float vector of spheres (bvh_scene.cpp)
    ls.valid = 0;
    const int padded = (count + S::W - 1) / S::W * S::W;
    for (int s = 0; s < padded; ++s) {
        const std::size_t k = first + std::size_t(s);
        const bool real = s < count && v.r2[k] > T(0);  // the padding sphere (r² = −inf) is never hit
        if (!real) {
            ls.f0[s] = ls.f1[s] = ls.f2[s] = ls.c[s] = ls.r[s] = ls.r2[s] = ls.id[s] = T(0);
            continue;
        }
        ls.valid |= 1u << s;
        if constexpr (Pinhole) {
            const T fx = v.basis.ex - v.cx[k], fy = v.basis.ey - v.cy[k], fz = v.basis.ez - v.cz[k];
            ls.f0[s] = fx, ls.f1[s] = fy, ls.f2[s] = fz, ls.c[s] = (fx * fx + fy * fy + fz * fz) - v.r2[k];
        } else {
            ls.f0[s] = v.cx[k], ls.f1[s] = v.cy[k], ls.f2[s] = v.zw - v.cz[k], ls.c[s] = T(0);
        }
        ls.r[s] = v.r[k], ls.r2[s] = v.r2[k], ls.id[s] = v.id[k];
    }
    const B u(std::numeric_limits<T>::epsilon());
    for (int s0 = 0; s0 < padded; s0 += S::W) {
        const B f0 = B::load_aligned(ls.f0 + s0), f1 = B::load_aligned(ls.f1 + s0), f2 = B::load_aligned(ls.f2 + s0);
        const B r = B::load_aligned(ls.r + s0);
        if constexpr (Pinhole) {
            const B len = xsimd::sqrt((f0 * f0 + f1 * f1) + f2 * f2);
            const B reach = r + B(T(40)) * u * (len + r) + B(T(4)) * u * ((xsimd::abs(f0) + xsimd::abs(f1)) + xsimd::abs(f2));
            const B low = ((len - r) - B(T(24)) * u * (len + r)) * (B(T(1)) - B(T(24)) * u);
            reach.store_aligned(ls.reach + s0);
            // Negative (around the eye), or NaN (|f|² overflowed): no bound.
            xsimd::select(!(low >= B(T(0))), -S::inf(), low).store_aligned(ls.lower + s0);
        } else {
            const B reach = r + B(T(40)) * u * (((xsimd::abs(f0) + xsimd::abs(f1)) + r) + B(T(v.window)));
            reach.store_aligned(ls.reach + s0);
            (f2 - r).store_aligned(ls.lower + s0);
        }
    }
}

/// Leaf spheres [first, first + count) against each tile of `span` whose bound they do not lie
/// beyond: the tile's vectors test and solve them (solve_tile).
template <class T, class Arch, bool Pinhole>
void visit_leaf(const CullView<T>& v, CullRegion<T, Arch>& g, std::uint32_t first, int count, TileSpan span,
                CullCounters& n) noexcept {
    LeafSpheres<T> ls;
    leaf_spheres<T, Arch, Pinhole>(v, first, count, ls);
    T nearest = std::numeric_limits<T>::infinity();
    for (const int s : set_bits(ls.valid)) nearest = std::min(nearest, ls.lower[s]);
    for (int y = span.y0; y <= span.y1; ++y)
        for (int x = span.x0; x <= span.x1; ++x) {
            const int t = y * kCullRegionTiles + x;
            if (!(nearest <= g.far[t])) continue;
            const unsigned solved = solve_tile<T, Arch, Pinhole>(v, ls, count, g, t);
            n.sphere_tiles += unsigned(std::popcount(solved));
            if (v.tested != nullptr)
                for (const int s : set_bits(solved))
                    std::atomic_ref<std::uint8_t>(v.tested[first + unsigned(s)]).store(1, std::memory_order_relaxed);
        }
}

}  // namespace
}  // namespace lanecast::detail
