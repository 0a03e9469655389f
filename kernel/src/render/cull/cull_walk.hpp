#pragma once
// One region of a culled render, start to finish (docs/design.md §10, §13): set up its tiles,
// walk the BVH front to back against their depth bounds, hand each leaf's spheres to the tiles
// they reach, write the pixels.
#include "bvh/bvh_stack.hpp"
#include "render/cull/cull_kernel.hpp"

#include <atomic>
#include <bit>
#include <cstdint>
#include <new>
#include <type_traits>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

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

/// A pending child: the nearest root it can hold, the node or leaf it is, the tiles it reaches.
struct CullEntry {
    float t;
    std::uint32_t first;
    std::uint8_t count;  ///< 0: node `first`; else a leaf of `count` spheres from `first`
    TileSpan span;
};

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
            xsimd::select(low < B(T(0)), -S::inf(), low).store_aligned(ls.lower + s0);
        } else {
            const B reach = r + B(T(40)) * u * (((xsimd::abs(f0) + xsimd::abs(f1)) + r) + B(T(v.disk.window)));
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

/// Starts loading a child that was pushed: a node's 4 cache lines, or a leaf's 6 sphere arrays
/// (at 10^6 spheres and more each is a miss to memory, and the walk does other work first).
template <class T>
inline void prefetch_child(const CullView<T>& v, std::uint32_t first, int count) noexcept {
    if (count == 0) {
        const char* node = reinterpret_cast<const char*>(v.bvh->nodes.data() + first);
        for (int line = 0; line < int(sizeof(BvhNode)); line += 64) __builtin_prefetch(node + line);
        return;
    }
    for (const T* a : {v.cx, v.cy, v.cz, v.r, v.r2, v.id}) __builtin_prefetch(a + first);
}

/// The walk: children near to far (BvhStack), a child kept only if its nearest possible root is
/// not beyond the farthest bound of the tiles it reaches; re-checked when popped, since the
/// bounds have only come nearer since it was pushed.
template <class T, class Arch, bool Pinhole>
void walk(const CullView<T>& v, CullRegion<T, Arch>& g, CullCounters& n) noexcept {
    BvhStack<CullEntry> stack;
    stack.push({-std::numeric_limits<float>::infinity(), 0, 0, {0, std::uint8_t(g.nx - 1), 0, std::uint8_t(g.ny - 1)}});
    while (!stack.empty()) {
        const CullEntry e = stack.pop();
        if (T(e.t) > g.far_over(e.span.x0, e.span.x1, e.span.y0, e.span.y1)) continue;
        if (e.count > 0) {
            ++n.leaves;
            visit_leaf<T, Arch, Pinhole>(v, g, e.first, e.count, e.span, n);
            continue;
        }
        ++n.nodes;
        const BvhNode& node = v.bvh->nodes[e.first];
        ChildRects cr;
        if constexpr (Pinhole) project_pinhole(node, v.box, v.hres, v.vres, cr);
        else project_ortho(node, v.box, v.hres, v.vres, cr);
        const int base = stack.mark();
        for (const int c : set_bits(cr.valid)) {
            const TileSpan sp = span_of(g, cr.c0[c], cr.c1[c], cr.r0[c], cr.r1[c]);
            if (sp.x0 > sp.x1 || T(cr.near[c]) > g.far_over(sp.x0, sp.x1, sp.y0, sp.y1)) continue;
            stack.push_by_distance(base, {cr.near[c], node.first[c], node.count[c], sp});
            prefetch_child(v, node.first[c], node.count[c]);
        }
    }
}

/// The region's pixels to the frame (store_block of the tile kernels).
template <class T, class Arch, bool Pinhole>
void store_region(const CullView<T>& v, const CullRegion<T, Arch>& g) noexcept {
    using R = CullRegion<T, Arch>;
    OrthoTile<T> out{};
    out.hres = v.hres, out.vres = v.vres;
    out.t_out = v.out.t, out.id_out = v.out.id, out.palette8 = v.out.palette8, out.rgb8_out = v.out.rgb8;
    for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x) {
            const int k = y * kCullRegionTiles + x;
            out.c0 = g.col_of(k, 0), out.r0 = g.row_of(k, 0);
            for (int j = 0; j < R::TV; ++j)
                if (g.bits[k][j] != 0)
                    store_block(out, g.row_of(k, j) - out.r0, g.col_of(k, j) - out.c0, g.bits[k][j], g.t[k][j], g.id[k][j]);
        }
}

template <class T, class Arch, bool Pinhole, bool Planes>
void cull_region(const CullView<T>& v, int region, void* scratch, CullCounters& n) noexcept {
    static_assert(std::is_trivially_default_constructible_v<CullRegion<T, Arch>> && alignof(CullRegion<T, Arch>) <= 64);
    const int across = (v.nx + kCullRegionTiles - 1) / kCullRegionTiles;
    CullRegion<T, Arch>& g = *new (scratch) CullRegion<T, Arch>;
    g.tx0 = (region % across) * kCullRegionTiles, g.ty0 = (region / across) * kCullRegionTiles;
    g.nx = std::min(kCullRegionTiles, v.nx - g.tx0), g.ny = std::min(kCullRegionTiles, v.ny - g.ty0);
    using R = CullRegion<T, Arch>;
    for (int k = 0; k < R::K; ++k) g.far[k] = -std::numeric_limits<T>::infinity();
    for (int c = 0; c < g.nx * kCullTileCols / R::BW; ++c)
        band_shape<T, Pinhole>(v, g.tx0 * kCullTileCols + c * R::BW, R::BW, false, g.col_shape[c]);
    for (int r = 0; r < g.ny * kCullTileRows / R::BH; ++r)
        band_shape<T, Pinhole>(v, g.ty0 * kCullTileRows + r * R::BH, R::BH, true, g.row_shape[r]);
    for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x) setup_tile<T, Arch, Pinhole, Planes>(v, g, y * kCullRegionTiles + x);
    walk<T, Arch, Pinhole>(v, g, n);
    store_region<T, Arch, Pinhole>(v, g);
}

/// One ISA's table of cull_region instances (CullKernels, [pinhole][has planes]).
template <class Arch>
CullKernels make_cull_kernels() noexcept {
    CullKernels k{};
    k.f32[0][0] = &cull_region<float, Arch, false, false>, k.f32[0][1] = &cull_region<float, Arch, false, true>;
    k.f32[1][0] = &cull_region<float, Arch, true, false>, k.f32[1][1] = &cull_region<float, Arch, true, true>;
    k.f64[0][0] = &cull_region<double, Arch, false, false>, k.f64[0][1] = &cull_region<double, Arch, false, true>;
    k.f64[1][0] = &cull_region<double, Arch, true, false>, k.f64[1][1] = &cull_region<double, Arch, true, true>;
    k.bytes_f32 = sizeof(CullRegion<float, Arch>), k.bytes_f64 = sizeof(CullRegion<double, Arch>);
    return k;
}

}  // namespace
}  // namespace lanecast::detail
