#pragma once
// A BVH leaf in a culled render (docs/design.md §10 "Views at scale"): its spheres' solve terms,
// root bounds and pixel rectangles, W at a time; then each sphere against the pixel vectors its
// rectangle reaches, solved with the tile kernels' own solves on just the pixels that can still
// take it.
#include "render/cull/cull_kernel.hpp"
#include "render/cull/leaf_rects.hpp"

#include <atomic>
#include <bit>
#include <cassert>
#include <cstdint>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// A leaf's spheres as the tiles read them: pinhole f = e − c and c = |f|² − r² (the pinhole
/// kernel's per-view terms), orthographic cx, cy and fz = zw − cz (f0, f1, f2; c unused); r,
/// r², id; `lower`, below every root; the pixels each can reach (LeafRects).
template <class T>
struct LeafSpheres {
    alignas(64) T f0[32], f1[32], f2[32], c[32], r[32], r2[32], id[32], lower[32];
    LeafRects<T> px;
    unsigned valid;  ///< which entries are spheres (r² > 0)
};

/// Leaf spheres [first, first + count) as the tiles read them, W at a time: the loads may read
/// up to W − 1 entries past the leaf, which the sphere arrays' padding (kSpherePad ≥ 16 in
/// scene_builder.cpp) keeps inside them. Pinhole lower = root_floor's bound with 24u margins
/// (its 16u, plus evaluating it in T); orthographic lower = fz − r (the tile kernel's bound:
/// √Δ ≤ r in rounded arithmetic too).
template <class T, class Arch, bool Pinhole>
void leaf_spheres(const CullView<T>& v, std::uint32_t first, int count, LeafSpheres<T>& ls) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    assert(count <= 16);  // leaves hold at most 16 spheres (bvh_scene.cpp)
    ls.valid = 0;
    const int padded = (count + S::W - 1) / S::W * S::W;
    const B u(std::numeric_limits<T>::epsilon());
    for (int s0 = 0; s0 < padded; s0 += S::W) {
        const std::size_t k = first + std::size_t(s0);
        const B cx = B::load_unaligned(v.cx + k), cy = B::load_unaligned(v.cy + k), cz = B::load_unaligned(v.cz + k);
        const B r = B::load_unaligned(v.r + k), r2 = B::load_unaligned(v.r2 + k);
        const unsigned in_leaf = count - s0 >= S::W ? (1u << S::W) - 1u : (1u << (count - s0)) - 1u;
        ls.valid |= (S::bits(r2 > B(T(0))) & in_leaf) << s0;
        B f0, f1, f2, len, low;
        if constexpr (Pinhole) {
            f0 = B(v.basis.ex) - cx, f1 = B(v.basis.ey) - cy, f2 = B(v.basis.ez) - cz;
            const B ff = (f0 * f0 + f1 * f1) + f2 * f2;  // |f|², as the pinhole kernel's c = |f|² − r² sums it
            (ff - r2).store_aligned(ls.c + s0);
            len = xsimd::sqrt(ff);
            low = ((len - r) - B(T(24)) * u * (len + r)) * (B(T(1)) - B(T(24)) * u);
            low = xsimd::select(!(low >= B(T(0))), -S::inf(), low);  // around the eye, or |f|² overflowed: no bound
        } else {
            f0 = cx, f1 = cy, f2 = B(v.zw) - cz;
            len = r;  // unused
            low = f2 - r;
        }
        leaf_rects<T, Arch, Pinhole>(v, f0, f1, f2, r, len, s0, ls.px);
        f0.store_aligned(ls.f0 + s0), f1.store_aligned(ls.f1 + s0), f2.store_aligned(ls.f2 + s0);
        r.store_aligned(ls.r + s0), r2.store_aligned(ls.r2 + s0), low.store_aligned(ls.lower + s0);
        B::load_unaligned(v.id + k).store_aligned(ls.id + s0);
    }
}

/// Bits [lo, hi] ∩ [base, base + n) of a vector row, relative to base (0 when they miss).
inline unsigned run_bits(int lo, int hi, int base, int n) noexcept {
    lo = std::max(lo, base), hi = std::min(hi, base + n - 1);
    return lo > hi ? 0u : ((2u << (hi - base)) - (1u << (lo - base)));
}

/// Sphere s of the leaf against pixel vector j of tile k, on the lanes `lanes` of its rectangle:
/// solved (the tile kernels' solve, committed as the nearest t, ties to the lower id) unless
/// every such lane already holds a nearer t than its root bound. Returns whether it was solved.
template <class T, class Arch, bool Pinhole>
bool solve_vector(const CullView<T>& v, const LeafSpheres<T>& ls, int s, CullRegion<T, Arch>& g, int k, int j,
                  unsigned lanes) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    using M = typename S::M;
    const VectorRays<T, Arch>& vr = g.ray[k][j];
    B best_t = g.t[k][j], best_id = g.id[k][j];
    M ok = vr.valid & S::lanes(lanes, 0);
    if (xsimd::none(ok & (best_t >= B(ls.lower[s])))) return false;
    B t;
    if constexpr (Pinhole) {
        const RayLanes<T, Arch> ray{{B(v.basis.ex), B(v.basis.ey), B(v.basis.ez)}, vr.d, vr.a, vr.inv_a, vr.sqrt_a,
                                    vr.valid, B(v.epsilon), S::inf(), B(T(1)), false};
        t = pinhole_sphere(ray, Batch3<T, Arch>{B(ls.f0[s]), B(ls.f1[s]), B(ls.f2[s])}, B(ls.c[s]), B(ls.r2[s]), ok);
    } else {
        t = ortho_sphere(Batch3<T, Arch>{vr.d.x - B(ls.f0[s]), vr.d.y - B(ls.f1[s]), B(ls.f2[s])}, B(ls.r2[s]),
                         B(v.epsilon), ok);
    }
    if (xsimd::none(ok)) return true;
    S::template commit<true>(ok, t, B(ls.id[s]), best_t, best_id);
    g.t[k][j] = best_t, g.id[k][j] = best_id;
    g.update_vector(k, j);
    return true;
}

/// Leaf spheres [first, first + count), each against the vectors of the region that its pixel
/// rectangle reaches and whose depth bound it does not lie beyond; then the bounds of the tiles
/// whose pixels changed are renewed.
template <class T, class Arch, bool Pinhole>
void visit_leaf(const CullView<T>& v, CullRegion<T, Arch>& g, std::uint32_t first, int count, CullCounters& n) noexcept {
    using R = CullRegion<T, Arch>;
    constexpr int BW = R::BW, BH = R::BH;
    LeafSpheres<T> ls;
    leaf_spheres<T, Arch, Pinhole>(v, first, count, ls);
    const int ox = g.tx0 * kCullTileCols, oy = g.ty0 * kCullTileRows;
    const int cols = g.nx * kCullTileCols, rows = g.ny * kCullTileRows;
    std::uint64_t dirty = 0;
    for (const int s : set_bits(ls.valid)) {
        // The rectangle in region pixels (the image's clamp already applied).
        const int c0 = std::max(int(ls.px.c0[s]) - ox, 0), c1 = std::min(int(ls.px.c1[s]) - ox, cols - 1);
        const int r0 = std::max(int(ls.px.r0[s]) - oy, 0), r1 = std::min(int(ls.px.r1[s]) - oy, rows - 1);
        if (c0 > c1 || r0 > r1) continue;
        const T lower = ls.lower[s];
        std::uint64_t tiles = 0;
        for (int y = r0 / BH * BH; y <= r1; y += BH) {
            unsigned row_lanes = 0;  // the vector rows' part of the lane mask: BW bits per row
            for (int l = 0; l < BH; ++l) row_lanes |= (y + l >= r0 && y + l <= r1 ? 1u : 0u) << (l * BW);
            for (int x = c0 / BW * BW; x <= c1; x += BW) {
                int k, j;
                R::vector_at(x, y, k, j);
                if (g.bits[k][j] == 0 || !(lower <= g.far_v[k][j])) continue;
                const unsigned lanes = row_lanes * run_bits(c0, c1, x, BW);
                if (solve_vector<T, Arch, Pinhole>(v, ls, s, g, k, j, lanes)) tiles |= std::uint64_t(1) << k;
            }
        }
        if (tiles == 0) continue;
        dirty |= tiles;
        n.sphere_tiles += unsigned(std::popcount(tiles));
        if (v.tested != nullptr) std::atomic_ref<std::uint8_t>(v.tested[first + unsigned(s)]).store(1, std::memory_order_relaxed);
    }
    for (; dirty != 0; dirty &= dirty - 1) g.update_far(std::countr_zero(dirty));
}

}  // namespace
}  // namespace lanecast::detail
