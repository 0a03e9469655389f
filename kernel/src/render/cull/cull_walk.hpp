#pragma once
// One region of a culled render, start to finish (docs/design.md §10, §13): set up its tiles,
// walk the BVH front to back against their depth bounds, hand each leaf's spheres to the tiles
// they reach, write the pixels.
#include "bvh/bvh_stack.hpp"
#include "render/cull/cull_kernel.hpp"

#include <atomic>
#include <bit>
#include <cstdint>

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

/// Up to 8 spheres from `first` as boxes (c ± r, rounded to float; the projection's pad covers
/// that rounding), projected as a node's children are.
template <class T, bool Pinhole>
void project_spheres(const CullView<T>& v, std::size_t first, int count, ChildRects& out) noexcept {
    BvhNode boxes;
    for (int c = 0; c < kBvhWidth; ++c) {
        const std::size_t k = first + std::size_t(c);
        const bool real = c < count && v.r2[k] > T(0);  // the padding sphere (r² = −inf) is never hit
        for (int a = 0; a < 3; ++a) {
            const T centre = a == 0 ? v.cx[k] : a == 1 ? v.cy[k] : v.cz[k];
            boxes.box[a][c] = real ? float(centre - v.r[k]) : std::numeric_limits<float>::infinity();
            boxes.box[a + 3][c] = real ? float(centre + v.r[k]) : -std::numeric_limits<float>::infinity();
        }
    }
    if constexpr (Pinhole) project_pinhole(boxes, v.box, v.hres, v.vres, out);
    else project_ortho(boxes, v.box, v.hres, v.vres, out);
}

/// Leaf spheres [first, first + count): their solve terms, pixels and root bounds, and per
/// region tile the mask of those that reach it with a bound not beyond the tile's; then every
/// tile with a mask solves them.
template <class T, class Arch, bool Pinhole>
void visit_leaf(const CullView<T>& v, CullRegion<T, Arch>& g, std::uint32_t first, int count, CullCounters& n) noexcept {
    using R = CullRegion<T, Arch>;
    LeafSpheres<T> ls;
    unsigned mask[R::K][R::TV];
    std::uint64_t touched = 0;
    for (int s0 = 0; s0 < count; s0 += kBvhWidth) {
        ChildRects cr;
        project_spheres<T, Pinhole>(v, first + std::size_t(s0), count - s0, cr);
        for (const int c : set_bits(cr.valid)) {
            const int s = s0 + c;
            const std::size_t k = first + std::size_t(s);
            if constexpr (Pinhole) {
                const T fx = v.basis.ex - v.cx[k], fy = v.basis.ey - v.cy[k], fz = v.basis.ez - v.cz[k];
                ls.f0[s] = fx, ls.f1[s] = fy, ls.f2[s] = fz, ls.c[s] = (fx * fx + fy * fy + fz * fz) - v.r2[k];
            } else {
                ls.f0[s] = v.cx[k], ls.f1[s] = v.cy[k], ls.f2[s] = v.zw - v.cz[k];
            }
            ls.r2[s] = v.r2[k], ls.id[s] = v.id[k], ls.lower[s] = T(cr.near[c]);
            const TileSpan sp = span_of(g, cr.c0[c], cr.c1[c], cr.r0[c], cr.r1[c]);
            for (int y = sp.y0; y <= sp.y1; ++y)
                for (int x = sp.x0; x <= sp.x1; ++x) {
                    const int t = y * kCullRegionTiles + x;
                    if (!(ls.lower[s] <= g.far[t])) continue;
                    if ((touched >> t & 1u) == 0) {
                        touched |= std::uint64_t(1) << t;
                        for (int j = 0; j < R::TV; ++j) mask[t][j] = 0;
                    }
                    for (int j = 0; j < R::TV; ++j) {
                        const int row = g.row_of(t, j);
                        const bool reach = row + R::BH - 1 >= cr.r0[c] && row <= cr.r1[c] && ls.lower[s] <= g.far_v[t][j];
                        mask[t][j] |= unsigned(reach) << s;
                    }
                }
        }
    }
    for (std::uint64_t left = touched; left != 0; left &= left - 1) {
        const int t = std::countr_zero(left);
        unsigned any = 0;
        for (int j = 0; j < R::TV; ++j) any |= mask[t][j];
        n.sphere_tiles += unsigned(std::popcount(any));
        if (v.tested != nullptr)
            for (const int s : set_bits(any))
                std::atomic_ref<std::uint8_t>(v.tested[first + unsigned(s)]).store(1, std::memory_order_relaxed);
        solve_tile<T, Arch, Pinhole>(v, ls, mask[t], g, t);
    }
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
            visit_leaf<T, Arch, Pinhole>(v, g, e.first, e.count, n);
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
void cull_region(const CullView<T>& v, int region, CullCounters& n) noexcept {
    const int across = (v.nx + kCullRegionTiles - 1) / kCullRegionTiles;
    CullRegion<T, Arch> g;
    g.tx0 = (region % across) * kCullRegionTiles, g.ty0 = (region / across) * kCullRegionTiles;
    g.nx = std::min(kCullRegionTiles, v.nx - g.tx0), g.ny = std::min(kCullRegionTiles, v.ny - g.ty0);
    for (int k = 0; k < CullRegion<T, Arch>::K; ++k) g.far[k] = -std::numeric_limits<T>::infinity();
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
    return k;
}

}  // namespace
}  // namespace lanecast::detail
