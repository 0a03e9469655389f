// Pinhole hit pass (docs/design.md §13). Stable scenes go through the pinhole tile kernel: one
// origin per view, f = e − c and |f|² − r² computed once per view, and — binned — each tile sees
// only the spheres whose projection reaches it, front to back, with early exit; unbinned, every
// sphere in id order. Both equal the general packet path on the same rays bit for bit (same
// operations). Textbook scenes take the general packet path itself (pinhole_packets.cpp).
#include "render/pinhole/pinhole_bins.hpp"
#include "render/pinhole/pinhole_render.hpp"
#include "render/render_kernels.hpp"
#include "render/tile_rows.hpp"

namespace lanecast::detail {

namespace {

template <class T>
PinholeTileFn<T> tile_fn(const Scene::Impl& m, bool binning) noexcept {
    const PinholeKernels& k = render_kernels(m.isa).pinhole;
    const int planes = m.soa<T>().view.planes.n > 0 ? 1 : 0;
    if constexpr (sizeof(T) == sizeof(float)) return k.f32[planes][binning ? 1 : 0];
    else return k.f64[planes][binning ? 1 : 0];
}

}  // namespace

template <class T>
void render_hits_pinhole(const Scene::Impl& m, const ViewPlane& vp, const RenderOptions& opt, int threads,
                         const HitTargets& out) {
    const PinholeCamera& cam = opt.camera.pinhole;
    if (m.quadratic != Quadratic::stable) return render_hits_pinhole_packets<T>(m, vp, cam, threads, out);
    // The calling thread's workspace (the render loop uses this reference).
    static thread_local PinholeWork<T> workspace;
    PinholeWork<T>& w = workspace;
    const SoaArrays<T>& a = m.soa<T>();
    const PinholeBasis<T> b = pinhole_basis<T>(cam, vp);
    const TileGrid g{(vp.hres + kPinTileCols - 1) / kPinTileCols, (vp.vres + kPinTileRows - 1) / kPinTileRows};
    prepare_pinhole_view(w, a, cam, vp, b, g, opt.binning, threads);
    // Unbinned, every tile tries all spheres in id order (columns in PinholeColumns order).
    const PinholeTile<T> tile{{{w.fx.data(), w.fy.data(), w.fz.data(), w.c.data(), a.r2.data(), nullptr, a.sid.data()},
                               nullptr, nullptr, a.view.spheres.n},
                              a.view.planes, a.view.epsilon, b.ex, b.ey, b.ez, b.ux, b.uy, b.uz, b.vx, b.vy, b.vz,
                              b.dwx, b.dwy, b.dwz, w.xs.data(), w.ys.data(), vp.hres, vp.vres, 0, 0, 0, 0,
                              out.t, out.id, out.palette8, out.rgb8};
    render_tile_rows(tile, g, kPinTileRows, threads, opt.binning ? &w.rows : nullptr,
                     [&](int ty, TileLists<T, PinholeColumns>& row) { fill_tiles(w.lists, g.nx, ty, row); },
                     tile_fn<T>(m, opt.binning), out.stop, out.done);
}

template void render_hits_pinhole<float>(const Scene::Impl&, const ViewPlane&, const RenderOptions&, int, const HitTargets&);
template void render_hits_pinhole<double>(const Scene::Impl&, const ViewPlane&, const RenderOptions&, int, const HitTargets&);

}  // namespace lanecast::detail
