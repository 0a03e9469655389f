#pragma once
// One region of a culled render, start to finish (docs/design.md §10, §13): set up its tiles,
// walk the BVH front to back against their depth bounds, hand each leaf's spheres to the tiles
// they reach, write the pixels.
#include "bvh/bvh_stack.hpp"
#include "render/cull/cull_leaf.hpp"
#include "render/ortho/ortho_tile.hpp"

#include <algorithm>
#include <cstdint>
#include <new>
#include <type_traits>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// A pending child: the nearest root it can hold, the node or leaf it is, the tiles it reaches
/// and, for a leaf, its pixels (region pixels [c0, c1] × [r0, r1]).
struct CullEntry {
    float t;
    std::uint32_t first;
    std::uint8_t count;  ///< 0: node `first`; else a leaf of `count` spheres from `first`
    TileSpan span;
    std::uint16_t c0, c1, r0, r1;
};

/// Starts loading a child that was pushed: a node's 4 cache lines, or a leaf's 6 sphere arrays
/// (at 10^6 spheres and more each is a miss to memory, and the walk does other work first).
template <class T>
inline void prefetch_child(const CullView<T>& v, std::uint32_t first, int count) noexcept {
    if (count == 0) return prefetch_node(*v.bvh, first);
    for (const T* a : {v.cx, v.cy, v.cz, v.r, v.r2, v.id}) __builtin_prefetch(a + first);
}

/// The walk: children near to far (BvhStack), a child kept only if its nearest possible root is
/// not beyond the farthest bound of the tiles it reaches; re-checked when popped, since the
/// bounds have only come nearer since it was pushed.
template <class T, class Arch, bool Pinhole>
void walk(const CullView<T>& v, CullRegion<T, Arch>& g, CullCounters& n) noexcept {
    BvhStack<CullEntry> stack;
    stack.push({-std::numeric_limits<float>::infinity(), 0, 0, {0, std::uint8_t(g.nx - 1), 0, std::uint8_t(g.ny - 1)}, 0, 0, 0, 0});
    while (!stack.empty()) {
        const CullEntry e = stack.pop();
        // The next entry's lines load while this one is visited (the nearest child, pushed last,
        // is popped at once: prefetching it when pushed would hide nothing).
        if (!stack.empty()) prefetch_child(v, stack.top().first, stack.top().count);
        if (T(e.t) > g.far_over(e.span.x0, e.span.x1, e.span.y0, e.span.y1)) continue;
        if (e.count > 0) {
            // A leaf covers a few vectors of the tiles it reaches: their own bounds are nearer.
            if (T(e.t) > g.far_pixels(e.c0, e.c1, e.r0, e.r1)) continue;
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
        const int ox = g.tx0 * kCullTileCols, oy = g.ty0 * kCullTileRows, w = g.nx * kCullTileCols, h = g.ny * kCullTileRows;
        const auto px = [](int p, int lo, int size) { return std::uint16_t(std::clamp(p - lo, 0, size - 1)); };
        for (const int c : set_bits(cr.valid)) {
            const TileSpan sp = span_of(g, cr.c0[c], cr.c1[c], cr.r0[c], cr.r1[c]);
            if (sp.x0 > sp.x1 || T(cr.near[c]) > g.far_over(sp.x0, sp.x1, sp.y0, sp.y1)) continue;
            stack.push_by_distance(base, {cr.near[c], node.first[c], node.count[c], sp, px(cr.c0[c], ox, w),
                                          px(cr.c1[c], ox, w), px(cr.r0[c], oy, h), px(cr.r1[c], oy, h)});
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
