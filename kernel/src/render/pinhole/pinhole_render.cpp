// Pinhole hit pass (docs/design.md §13). Stable scenes go through the pinhole tile kernel: one
// origin per view, f = e − c and |f|² − r² computed once per view, and — binned — each tile sees
// only the spheres whose projection reaches it, front to back, with early exit; unbinned, every
// sphere in id order. Both equal the general packet path on the same rays bit for bit (same
// operations). Textbook scenes take the general packet path itself (pinhole_packets.cpp).
#include "render/pinhole/pinhole_bins.hpp"
#include "render/pinhole/pinhole_render.hpp"
#include "render/render_kernels.hpp"

#include <omp.h>

#include <algorithm>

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
    // The calling thread's workspace (the parallel region below uses this reference).
    static thread_local PinholeWork<T> workspace;
    PinholeWork<T>& w = workspace;
    const SoaArrays<T>& a = m.soa<T>();
    const PinholeBasis<T> b = pinhole_basis<T>(cam, vp);
    const int nx = (vp.hres + kPinTileCols - 1) / kPinTileCols, ny = (vp.vres + kPinTileRows - 1) / kPinTileRows;
    prepare_pinhole_view(w, a, cam, vp, b, nx, ny, opt.binning, threads);
    const PinholeTileFn<T> fn = tile_fn<T>(m, opt.binning);
    // Work items are whole rows of tiles, so no output cache line is written by two threads.
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        PinholeTile<T> tl{w.fx.data(), w.fy.data(), w.fz.data(), w.c.data(), a.r2.data(), nullptr, a.sid.data(),
                          nullptr, nullptr, a.view.spheres.n, a.view.planes, a.view.epsilon,
                          b.ex, b.ey, b.ez, b.ux, b.uy, b.uz, b.vx, b.vy, b.vz, b.dwx, b.dwy, b.dwz,
                          w.xs.data(), w.ys.data(), vp.hres, vp.vres, 0, 0, 0, 0, out.t, out.id, out.palette8, out.rgb8};
        PinholeTiled<T>* const tiled = opt.binning ? &w.rows[std::size_t(omp_get_thread_num())] : nullptr;
#pragma omp for schedule(dynamic, 1)
        for (int ty = 0; ty < ny; ++ty) {
            if (opt.binning) fill_pinhole_row(w, nx, ty, *tiled);
            for (int tx = 0; tx < nx; ++tx) {
                tl.c0 = tx * kPinTileCols, tl.r0 = ty * kPinTileRows;
                tl.w = std::min(kPinTileCols, vp.hres - tl.c0), tl.h = std::min(kPinTileRows, vp.vres - tl.r0);
                if (opt.binning) {
                    const std::size_t e = tiled->start[std::size_t(tx)];
                    tl.fx = tiled->fx.data() + e, tl.fy = tiled->fy.data() + e, tl.fz = tiled->fz.data() + e;
                    tl.c = tiled->c.data() + e, tl.r2 = tiled->r2.data() + e, tl.lower = tiled->lower.data() + e;
                    tl.id = tiled->id.data() + e, tl.row0 = tiled->row0.data() + e, tl.row1 = tiled->row1.data() + e;
                    tl.ns = tiled->start[std::size_t(tx) + 1] - e;
                }
                fn(tl);
            }
        }
    }
}

template void render_hits_pinhole<float>(const Scene::Impl&, const ViewPlane&, const RenderOptions&, int, const HitTargets&);
template void render_hits_pinhole<double>(const Scene::Impl&, const ViewPlane&, const RenderOptions&, int, const HitTargets&);

}  // namespace lanecast::detail
