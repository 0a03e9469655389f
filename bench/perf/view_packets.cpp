#include "view_packets.hpp"

namespace lanecast::bench {

namespace {

/// Pixel (row, column) of lane l of packet k (view_packets.hpp), or false beyond the frame.
bool pixel_of(const ViewPlane& vp, int kx, std::size_t k, int l, int& r, int& c) {
    r = 2 * int(k / std::size_t(kx)) + l / 4, c = 4 * int(k % std::size_t(kx)) + l % 4;
    return r < vp.vres && c < vp.hres;
}

Ray<float> orthographic_ray(const ViewPlane& vp, int r, int c) {
    const auto s = float(vp.pixel_size);  // the renderer's rounding: both factors in float
    return {s * float(double(c) - 0.5 * vp.hres + 0.5), s * float(double(r) - 0.5 * vp.vres + 0.5), float(vp.zw), 0, 0, -1};
}

}  // namespace

ViewPackets view_packets(const Camera& camera, const ViewPlane& vp) {
    ViewPackets out;
    out.kx = (vp.hres + 3) / 4;
    const int ky = (vp.vres + 1) / 2;
    out.packets.resize(std::size_t(out.kx) * std::size_t(ky));
    for (std::size_t k = 0; k < out.packets.size(); ++k)
        for (int l = 0; l < 8; ++l) {
            int r = 0, c = 0;
            if (!pixel_of(vp, out.kx, k, l, r, c)) r = 0, c = 0;
            const Ray<float> ray = camera.projection == Projection::pinhole ? pinhole_ray<float>(camera.pinhole, vp, r, c)
                                                                            : orthographic_ray(vp, r, c);
            RayPacket<float>& p = out.packets[k];
            p.ox[l] = ray.ox, p.oy[l] = ray.oy, p.oz[l] = ray.oz, p.dx[l] = ray.dx, p.dy[l] = ray.dy, p.dz[l] = ray.dz;
        }
    return out;
}

void write_hits(Frame& frame, const ViewPlane& vp, const ViewPackets& p, std::span<const HitPacket<float>> hits,
                const Scene& scene) {
    const std::size_t n = std::size_t(vp.hres) * std::size_t(vp.vres);
    frame.hres = vp.hres, frame.vres = vp.vres;
    frame.id.resize(n), frame.t.resize(n), frame.rgb.resize(n);
    const Color background = scene.background();
    for (std::size_t k = 0; k < p.packets.size(); ++k)
        for (int l = 0; l < 8; ++l) {
            int r = 0, c = 0;
            if (!pixel_of(vp, p.kx, k, l, r, c)) continue;
            const std::size_t i = std::size_t(r) * std::size_t(vp.hres) + std::size_t(c);
            frame.id[i] = hits[k].id[l], frame.t[i] = hits[k].t[l];
            frame.rgb[i] = frame.id[i] < 0 ? background : scene.color(frame.id[i]);
        }
}

}  // namespace lanecast::bench
