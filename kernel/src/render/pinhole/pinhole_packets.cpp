// Pinhole renders through the general packet kernel: 8 pixels of a row per RayPacket, built with
// the same arithmetic as pinhole_ray. Textbook scenes render this way.
#include "render/pinhole/pinhole_basis.hpp"
#include "render/pinhole/pinhole_render.hpp"

#include <algorithm>

namespace lanecast::detail {

namespace {

void write_pixel(const HitTargets& out, const ViewPlane& vp, int r, int c, double t, std::int32_t id) noexcept {
    const std::size_t px = std::size_t(r) * std::size_t(vp.hres) + std::size_t(c);
    if (out.t != nullptr) out.t[px] = t;
    if (out.id != nullptr) out.id[px] = id;
    if (out.rgb8 != nullptr) {
        const std::size_t png = (std::size_t(vp.vres - 1 - r) * std::size_t(vp.hres) + std::size_t(c)) * 3;
        for (std::size_t ch = 0; ch < 3; ++ch) out.rgb8[png + ch] = out.palette8[4 * std::size_t(id + 1) + ch];
    }
}

}  // namespace

template <class T>
void render_hits_pinhole_packets(const Scene::Impl& m, const ViewPlane& vp, const PinholeCamera& cam, int threads,
                                 const HitTargets& out) {
    const KernelsFor<T>& k = m.kernels_for<T>();
    const PinholeBasis<T> b = pinhole_basis<T>(cam, vp);
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads) if (threads > 1)
    for (int r = 0; r < vp.vres; ++r) {
        if (out.stop != nullptr && out.stop->load(std::memory_order_relaxed)) continue;
        RayPacket<T> p;
        HitPacket<T> h;
        const T y = b.y_of(r);
        for (int c0 = 0; c0 < vp.hres; c0 += kPacketSize) {
            const int n = std::min(kPacketSize, vp.hres - c0);
            for (int l = 0; l < kPacketSize; ++l) {
                T dx, dy, dz;
                pinhole_direction(b, b.x_of(c0 + std::min(l, n - 1)), y, dx, dy, dz);
                const T inv = T(1) / std::sqrt((dx * dx + dy * dy) + dz * dz);
                p.ox[l] = b.ex, p.oy[l] = b.ey, p.oz[l] = b.ez;
                p.dx[l] = dx * inv, p.dy[l] = dy * inv, p.dz[l] = dz * inv;
            }
            k.packet[m.variant](m.soa<T>().view, p, nullptr, h, lanes_first(n));
            for (int l = 0; l < n; ++l) write_pixel(out, vp, r, c0 + l, double(h.t[l]), h.id[l]);
        }
        count_done(out.done, std::uint64_t(vp.hres));
    }
}

template void render_hits_pinhole_packets<float>(const Scene::Impl&, const ViewPlane&, const PinholeCamera&, int,
                                                 const HitTargets&);
template void render_hits_pinhole_packets<double>(const Scene::Impl&, const ViewPlane&, const PinholeCamera&, int,
                                                  const HitTargets&);

}  // namespace lanecast::detail
