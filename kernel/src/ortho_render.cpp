// Orthographic hit pass. Stable scenes go through the tile kernel: binned (each tile sees only
// the spheres whose disks reach it, front to back, with early exit) or unbinned (all spheres in
// id order) — the same arithmetic either way, so both give identical ids and t. Textbook scenes
// take the coherent packet kernel row by row (their rounding admits no exact lower bound).
#include "bins.hpp"
#include "ortho_render.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lanecast::detail {

namespace {

template <class T>
struct ViewRays {
    AlignedVector<T> xs, ys;  ///< eq. 3.10 origins per column / row, padded to whole tiles
    AlignedVector<T> fz, lower;  ///< per sphere: zw − cz and fz − r
};

template <class T>
ViewRays<T> view_rays(const SoaArrays<T>& a, const ViewPlane& vp, int cols, int rows) {
    ViewRays<T> v;
    const T s = T(vp.pixel_size), zw = T(vp.zw);
    for (int c = 0; c < cols; ++c) v.xs.push_back(s * T(double(c) - 0.5 * vp.hres + 0.5));
    for (int r = 0; r < rows; ++r) v.ys.push_back(s * T(double(r) - 0.5 * vp.vres + 0.5));
    for (std::size_t i = 0; i < a.view.spheres.n; ++i) {
        v.fz.push_back(zw - a.cz[i]);
        v.lower.push_back(v.fz[i] - a.r[i]);
    }
    return v;
}

// Inclusive pixel rectangle of sphere i's disk, widened by a margin that covers the rounding
// of origins and offsets in T (a few ulp of the coordinates, in pixels, plus one pixel).
template <class T>
DiskRect disk_rect(const SoaArrays<T>& a, const ViewRays<T>& v, std::size_t i, const ViewPlane& vp, T eps) {
    if (!(v.fz[i] + a.r[i] > eps)) return {0, -1, 0, -1};  // behind the view plane: never hit
    const double s = vp.pixel_size, u = std::numeric_limits<T>::epsilon();
    const double reach = double(a.r[i]) * (1 + 8 * u);
    const double extent = std::fabs(double(a.cx[i])) + std::fabs(double(a.cy[i])) + double(a.r[i]) +
                          s * (vp.hres + vp.vres);
    const double margin = 1 + 8 * u * extent / s;
    auto lo = [&](double centre, int n) { return std::max(0.0, std::floor((centre - reach) / s + 0.5 * n - 0.5 - margin)); };
    auto hi = [&](double centre, int n) { return std::min(n - 1.0, std::ceil((centre + reach) / s + 0.5 * n - 0.5 + margin)); };
    return {int(lo(a.cx[i], vp.hres)), int(hi(a.cx[i], vp.hres)), int(lo(a.cy[i], vp.vres)), int(hi(a.cy[i], vp.vres))};
}

// The per-thread copy of one tile's spheres, front to back.
template <class T>
struct TileSpheres {
    std::vector<std::uint32_t> order;
    AlignedVector<T> cx, cy, fz, r2, lower, id;

    void gather(const SoaArrays<T>& a, const ViewRays<T>& v, const std::uint32_t* first, const std::uint32_t* last) {
        order.assign(first, last);
        // Front to back by lower bound; equal bounds keep id order (the items are in id order).
        std::sort(order.begin(), order.end(), [&](std::uint32_t p, std::uint32_t q) {
            return v.lower[p] < v.lower[q] || (v.lower[p] == v.lower[q] && p < q);
        });
        if (cx.size() < order.size())
            for (auto* vec : {&cx, &cy, &fz, &r2, &lower, &id}) vec->resize(2 * order.size());
        for (std::size_t k = 0; k < order.size(); ++k) {
            const std::uint32_t i = order[k];
            cx[k] = a.cx[i], cy[k] = a.cy[i], fz[k] = v.fz[i], r2[k] = a.r2[i], lower[k] = v.lower[i], id[k] = a.sid[i];
        }
    }
};

template <class T>
void render_tiles(const Scene::Impl& m, const ViewPlane& vp, bool binning, int threads, const HitTargets& out) {
    const SoaArrays<T>& a = m.soa<T>();
    const KernelsFor<T>& k = m.kernels_for<T>();
    const TileGrid g{vp.hres, vp.vres, kTileCols, kTileRows, (vp.hres + kTileCols - 1) / kTileCols,
                     (vp.vres + kTileRows - 1) / kTileRows};
    const ViewRays<T> v = view_rays(a, vp, g.nx * kTileCols, g.ny * kTileRows);
    Bins bins;
    if (binning) {
        std::vector<DiskRect> rects(a.view.spheres.n);
        for (std::size_t i = 0; i < rects.size(); ++i) rects[i] = disk_rect(a, v, i, vp, a.view.epsilon);
        bin_spheres(g, rects, bins);
    }
    const int tiles = g.nx * g.ny;
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        TileSpheres<T> local;
        OrthoTile<T> tl{a.cx.data(), a.cy.data(), v.fz.data(), a.r2.data(), v.lower.data(), a.sid.data(),
                        a.view.spheres.n, binning, a.view.planes, a.view.epsilon, T(vp.zw), v.xs.data(), v.ys.data(),
                        vp.hres, vp.vres, 0, 0, 0, 0, out.t, out.id, out.palette8, out.rgb8};
#pragma omp for schedule(dynamic, 4)
        for (int t = 0; t < tiles; ++t) {
            const int tx = t % g.nx, ty = t / g.nx;
            tl.c0 = tx * kTileCols, tl.r0 = ty * kTileRows;
            tl.w = std::min(kTileCols, vp.hres - tl.c0), tl.h = std::min(kTileRows, vp.vres - tl.r0);
            if (binning) {
                local.gather(a, v, bins.items.data() + bins.start[std::size_t(t)], bins.items.data() + bins.start[std::size_t(t) + 1]);
                tl.cx = local.cx.data(), tl.cy = local.cy.data(), tl.fz = local.fz.data(), tl.r2 = local.r2.data();
                tl.lower = local.lower.data(), tl.id = local.id.data(), tl.ns = local.order.size();
            }
            k.ortho_tile[a.view.planes.n > 0 ? 1 : 0](tl);
        }
    }
}

template <class T>
void render_rows_coherent(const Scene::Impl& m, const ViewPlane& vp, int threads, const HitTargets& out) {
    const KernelsFor<T>& k = m.kernels_for<T>();
    const T s = T(vp.pixel_size);
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads) if (threads > 1)
    for (int r = 0; r < vp.vres; ++r) {
        CoherentPacket<T> p{};
        HitPacket<T> h;
        for (int c0 = 0; c0 < vp.hres; c0 += kPacketSize) {
            const int n = std::min(kPacketSize, vp.hres - c0);
            for (int l = 0; l < kPacketSize; ++l) {
                p.ox[l] = s * T(double(c0 + l) - 0.5 * vp.hres + 0.5);
                p.oy[l] = s * T(double(r) - 0.5 * vp.vres + 0.5);
                p.oz[l] = T(vp.zw);
            }
            k.coherent[m.variant](m.soa<T>().view, p, h, lanes_first(n));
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
