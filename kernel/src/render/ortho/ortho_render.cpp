// Orthographic hit pass. Stable scenes go through the tile kernel: binned (each tile sees only
// the spheres whose disks reach it, front to back, with early exit) or unbinned (all spheres in
// id order) — the same arithmetic either way, so both give identical ids and t. Textbook scenes
// take the coherent packet kernel row by row (their rounding admits no exact lower bound).
#include "render/ortho/ortho_bins.hpp"
#include "render/ortho/ortho_render.hpp"
#include "render/tile_rows.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lanecast::detail {

namespace {

// Everything a render derives from the view, kept per thread between renders so that a steady
// stream of renders allocates (and zero-fills) nothing.
template <class T>
struct ViewWork {
    AlignedVector<T> xs, ys;     ///< eq. 3.10 origins per column / row, padded to whole tiles
    AlignedVector<T> fz, lower;  ///< unbinned only, per sphere: zw − cz and fz − r
    RowLists<T, OrthoColumns> lists;
    std::vector<TileLists<T, OrthoColumns>> rows;  ///< per thread of the render: the tile row it is on
};

template <class T>
void view_rays(ViewWork<T>& v, const ViewPlane& vp, int cols, int rows) {
    const T s = T(vp.pixel_size);
    v.xs.resize(std::size_t(cols)), v.ys.resize(std::size_t(rows));
    for (int c = 0; c < cols; ++c) v.xs[std::size_t(c)] = s * T(double(c) - 0.5 * vp.hres + 0.5);
    for (int r = 0; r < rows; ++r) v.ys[std::size_t(r)] = s * T(double(r) - 0.5 * vp.vres + 0.5);
}

template <class T>
void view_spheres(ViewWork<T>& v, const SoaArrays<T>& a, const ViewPlane& vp) {
    const T zw = T(vp.zw);
    const std::size_t n = a.view.spheres.n;
    v.fz.resize(n), v.lower.resize(n);
    for (std::size_t i = 0; i < n; ++i) v.fz[i] = zw - a.cz[i], v.lower[i] = v.fz[i] - a.r[i];
}

template <class T>
void render_tiles(const Scene::Impl& m, const ViewPlane& vp, bool binning, int threads, const HitTargets& out) {
    // The calling thread's workspace; the render loop must use this reference (a thread_local
    // named inside its parallel region would be each worker's own, empty, instance).
    static thread_local ViewWork<T> workspace;
    ViewWork<T>& v = workspace;
    const SoaArrays<T>& a = m.soa<T>();
    const KernelsFor<T>& k = m.kernels_for<T>();
    const TileGrid g{(vp.hres + kTileCols - 1) / kTileCols, (vp.vres + kTileRows - 1) / kTileRows};
    view_rays(v, vp, g.nx * kTileCols, g.ny * kTileRows);
    const std::size_t n = a.view.spheres.n;
    if (binning) {
        const FrontToBack<T>& f = m.ortho_order.get(a.cx.data(), a.cy.data(), a.cz.data(), a.r.data(), a.r2.data(), a.sid.data(), n);
        bin_rows(g, BinInput<T>{f.cx.data(), f.cy.data(), f.cz.data(), f.r.data(), f.r2.data(), f.id.data(), n, vp.pixel_size,
                                vp.zw, vp.hres, vp.vres, a.view.epsilon},
                 threads, v.lists);
        size_row_buffers(v.rows, v.lists, g.nx, threads);
    } else {
        view_spheres(v, a, vp);
    }
    // Unbinned, every tile tries all spheres in id order (columns in OrthoColumns order).
    const OrthoTile<T> tile{{{a.cx.data(), a.cy.data(), v.fz.data(), a.r2.data(), v.lower.data(), a.sid.data()},
                             nullptr, nullptr, n},
                            a.view.planes, a.view.epsilon, T(vp.zw), v.xs.data(), v.ys.data(), vp.hres, vp.vres, 0, 0, 0, 0,
                            out.t, out.id, out.palette8, out.rgb8};
    render_tile_rows(tile, g, kTileRows, threads, binning ? &v.rows : nullptr,
                     [&](int ty, TileLists<T, OrthoColumns>& row) { fill_row(g, v.lists, ty, row); },
                     k.ortho_tile[a.view.planes.n > 0 ? 1 : 0][binning ? 1 : 0], out.stop, out.done);
}

template <class T>
void render_rows_coherent(const Scene::Impl& m, const ViewPlane& vp, int threads, const HitTargets& out) {
    const KernelsFor<T>& k = m.kernels_for<T>();
    const T s = T(vp.pixel_size);
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads) if (threads > 1)
    for (int r = 0; r < vp.vres; ++r) {
        if (out.stop != nullptr && out.stop->load(std::memory_order_relaxed)) continue;
        CoherentPacket<T> p{};
        HitPacket<T> h;
        for (int c0 = 0; c0 < vp.hres; c0 += kPacketSize) {
            const int n = std::min(kPacketSize, vp.hres - c0);
            for (int l = 0; l < kPacketSize; ++l) {
                p.ox[l] = s * T(double(c0 + l) - 0.5 * vp.hres + 0.5);
                p.oy[l] = s * T(double(r) - 0.5 * vp.vres + 0.5);
                p.oz[l] = T(vp.zw);
            }
            k.coherent[m.variant](m.soa<T>().view, p, nullptr, h, lanes_first(n));
            for (int l = 0; l < n; ++l) {
                const std::size_t px = std::size_t(r) * std::size_t(vp.hres) + std::size_t(c0 + l);
                if (out.t != nullptr) out.t[px] = double(h.t[l]);
                if (out.id != nullptr) out.id[px] = h.id[l];
                if (out.rgb8 != nullptr) {
                    const std::size_t png = (std::size_t(vp.vres - 1 - r) * std::size_t(vp.hres) + std::size_t(c0 + l)) * 3;
                    for (int ch = 0; ch < 3; ++ch) out.rgb8[png + std::size_t(ch)] = out.palette8[4 * std::size_t(h.id[l] + 1) + std::size_t(ch)];
                }
            }
        }
        count_done(out.done, std::uint64_t(vp.hres));
    }
}

}  // namespace

template <class T>
void render_hits(const Scene::Impl& m, const ViewPlane& vp, const RenderOptions& opt, int threads, const HitTargets& out) {
    if (m.quadratic == Quadratic::stable)
        render_tiles<T>(m, vp, opt.binning, threads, out);
    else
        render_rows_coherent<T>(m, vp, threads, out);
}

template void render_hits<float>(const Scene::Impl&, const ViewPlane&, const RenderOptions&, int, const HitTargets&);
template void render_hits<double>(const Scene::Impl&, const ViewPlane&, const RenderOptions&, int, const HitTargets&);

}  // namespace lanecast::detail
