// The culled hit pass: the per-view constants of both cameras, then the regions on the render's
// threads (docs/design.md §10, §13). Regions are independent — each walks the tree for its own
// tiles — so the pixels and the counts are the same for any number of threads.
#include "common/rounding.hpp"
#include "render/cull/cull_render.hpp"
#include "render/cull/cull_view.hpp"
#include "render/render_kernels.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lanecast::detail {

namespace {

// The largest view-plane slope |x|/d of a pinhole view, from its corner pixels.
double widest_slope(const ViewPlane& vp, const PinholeCamera& cam) noexcept {
    return vp.pixel_size / cam.zoom * 0.5 * std::max(vp.hres, vp.vres) / cam.distance;
}

template <class T>
struct CullWork {
    AlignedVector<T> xs, ys;
    std::vector<std::uint8_t> tested;
    std::vector<CullCounters> counters;
    AlignedVector<std::byte> regions;  ///< per thread, one region's state (CullKernels::bytes)
};

// The pad of node_project.hpp, and the float terms of each camera's box projection.
template <class T>
BoxProjection box_projection(const Scene::Impl& m, const ViewPlane& vp, const Camera& cam, const PinholeBasis<T>& b,
                             const Frame3& fr) noexcept {
    const double uf = 0x1p-24, ut = std::numeric_limits<T>::epsilon() / 2;
    BoxProjection p{};
    const bool pinhole = cam.projection == Projection::pinhole;
    const double reach = pinhole ? std::fabs(double(b.ex)) + std::fabs(double(b.ey)) + std::fabs(double(b.ez))
                                 : vp.pixel_size * (vp.hres + vp.vres) + std::fabs(vp.zw);
    p.pad = float_above((16 * uf + 64 * ut) * (reach + m.bvh.extent));
    p.hc = float(0.5 * vp.hres - 0.5), p.vc = float(0.5 * vp.vres - 0.5);
    if (!pinhole) {
        p.inv_s = float(1 / vp.pixel_size), p.zw = float(vp.zw);
        return p;
    }
    const Vec3* axes[3] = {&fr.u, &fr.v, &fr.w};
    float* out[3] = {p.u, p.v, p.w};
    for (int k = 0; k < 3; ++k) out[k][0] = float(axes[k]->x), out[k][1] = float(axes[k]->y), out[k][2] = float(axes[k]->z);
    p.e[0] = float(b.ex), p.e[1] = float(b.ey), p.e[2] = float(b.ez);
    p.per_slope = float(cam.pinhole.distance * cam.pinhole.zoom / vp.pixel_size);
    p.ray_slack = float(32 * (ut + uf));
    return p;
}

}  // namespace

bool culls(const Scene::Impl& m, const ViewPlane& vp, const Camera& camera) noexcept {
    if (m.accel != Accel::bvh || m.bvh.nodes.empty() || m.quadratic != Quadratic::stable) return false;
    const bool pinhole = camera.projection == Projection::pinhole;
    if (pinhole) {
        // Slopes below 2^10 keep the projection's margins small; d within 2^±60 keeps |D|² a
        // normal number, so no pinhole ray is ever rescaled (the tiles keep no scale).
        // A half pixel must subtend more than 2^-16 everywhere, far beyond the rays' few-u error
        // in angle (the margin of the tiles' frustum planes, cull_kernel.hpp).
        const double d = camera.pinhole.distance, slope = widest_slope(vp, camera.pinhole);
        const double half_pixel = 0.5 * vp.pixel_size / camera.pinhole.zoom / d / (1 + slope * slope);
        if (!(slope < 0x1p10 && d > 0x1p-60 && d * (1 + slope) < 0x1p60 && half_pixel > 0x1p-16)) return false;
    }
    if (m.accel_forced) return true;
    // The measured crossovers against per-view binning (docs/performance.md, "Views at scale").
    if (!pinhole) return m.spheres >= kCullOrthoFrom;
    const BvhNode& root = m.bvh.nodes[0];
    const Vec3& e = camera.pinhole.eye;
    bool inside = false;
    for (int c = 0; c < kBvhWidth; ++c)
        inside = inside || (e.x >= root.box[0][c] && e.x <= root.box[3][c] && e.y >= root.box[1][c] &&
                            e.y <= root.box[4][c] && e.z >= root.box[2][c] && e.z <= root.box[5][c]);
    return m.spheres >= (inside ? kCullInsideFrom : kCullOutsideFrom);
}

template <class T>
void render_hits_culled(const Scene::Impl& m, const ViewPlane& vp, const RenderOptions& opt, int threads,
                        const HitTargets& out) {
    static thread_local CullWork<T> work;  // the calling thread's; the region below uses this reference
    CullWork<T>& w = work;
    const SoaArrays<T>& a = m.soa<T>();
    const bool pinhole = opt.camera.projection == Projection::pinhole;
    CullView<T> v{};
    v.bvh = &m.bvh;
    v.cx = a.cx.data(), v.cy = a.cy.data(), v.cz = a.cz.data(), v.r = a.r.data(), v.r2 = a.r2.data(), v.id = a.sid.data();
    v.planes = a.view.planes, v.epsilon = a.view.epsilon;
    v.hres = vp.hres, v.vres = vp.vres;
    v.nx = (vp.hres + kCullTileCols - 1) / kCullTileCols, v.ny = (vp.vres + kCullTileRows - 1) / kCullTileRows;
    const PinholeCamera& cam = opt.camera.pinhole;
    v.distance = cam.distance;
    v.frame = pinhole ? pinhole_frame(cam) : Frame3{};
    v.basis = pinhole ? pinhole_basis<T>(cam, vp) : PinholeBasis<T>{};
    v.zw = T(vp.zw);
    v.window = vp.pixel_size * (vp.hres + vp.vres);
    v.per = (pinhole ? cam.zoom : 1.0) / vp.pixel_size;
    v.hc = 0.5 * vp.hres - 0.5, v.vc = 0.5 * vp.vres - 0.5;
    v.box = box_projection<T>(m, vp, opt.camera, v.basis, v.frame);
    // Per column and row over whole tiles: the pinhole view-plane x, y (PinholeBasis), or the
    // orthographic origins (eq. 3.10, as ortho_render.cpp rounds them).
    w.xs.resize(std::size_t(v.nx) * kCullTileCols), w.ys.resize(std::size_t(v.ny) * kCullTileRows);
    const T s = T(vp.pixel_size);
    for (std::size_t c = 0; c < w.xs.size(); ++c) w.xs[c] = pinhole ? v.basis.x_of(int(c)) : s * T(double(c) - 0.5 * vp.hres + 0.5);
    for (std::size_t r = 0; r < w.ys.size(); ++r) w.ys[r] = pinhole ? v.basis.y_of(int(r)) : s * T(double(r) - 0.5 * vp.vres + 0.5);
    v.xs = w.xs.data(), v.ys = w.ys.data();
    v.out = out;
    if (opt.stats != nullptr) w.tested.assign(a.view.spheres.n, 0), v.tested = w.tested.data();
    w.counters.assign(std::size_t(std::max(threads, 1)), CullCounters{});
    const CullKernels& k = render_kernels(m.isa).cull;
    const int planes = a.view.planes.n > 0 ? 1 : 0;
    CullFn<T> fn;
    if constexpr (sizeof(T) == sizeof(float)) fn = k.f32[pinhole ? 1 : 0][planes];
    else fn = k.f64[pinhole ? 1 : 0][planes];
    const std::size_t bytes = ((sizeof(T) == sizeof(float) ? k.bytes_f32 : k.bytes_f64) + 63) / 64 * 64;
    w.regions.resize(bytes * std::size_t(std::max(threads, 1)));
    const int across = (v.nx + kCullRegionTiles - 1) / kCullRegionTiles;
    const int regions = ((v.ny + kCullRegionTiles - 1) / kCullRegionTiles) * across;
    static_assert(kCullTileRows == kCullTileCols, "regions are square");
    constexpr int kRegionPixels = kCullRegionTiles * kCullTileCols;
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        const std::size_t me = std::size_t(omp_get_thread_num());
        CullCounters n;  // the thread's own: counted per node, so never in a line another thread writes
        void* const scratch = w.regions.data() + me * bytes;
#pragma omp for schedule(dynamic, 1)
        for (int g = 0; g < regions; ++g) {
            if (out.stop != nullptr && out.stop->load(std::memory_order_relaxed)) continue;
            fn(v, g, scratch, n);
            const int x0 = (g % across) * kRegionPixels, y0 = (g / across) * kRegionPixels;
            count_done(out.done, std::uint64_t(std::min(kRegionPixels, vp.hres - x0)) * std::uint64_t(std::min(kRegionPixels, vp.vres - y0)));
        }
        w.counters[me] = n;
    }
    if (opt.stats == nullptr) return;
    RenderStats& st = *opt.stats;
    st = RenderStats{};
    for (const CullCounters& n : w.counters) st.nodes_visited += n.nodes, st.leaves_visited += n.leaves, st.sphere_tiles += n.sphere_tiles;
    st.spheres_tested = std::uint64_t(std::count(w.tested.begin(), w.tested.end(), std::uint8_t(1)));
}

template void render_hits_culled<float>(const Scene::Impl&, const ViewPlane&, const RenderOptions&, int, const HitTargets&);
template void render_hits_culled<double>(const Scene::Impl&, const ViewPlane&, const RenderOptions&, int, const HitTargets&);

}  // namespace lanecast::detail
