#include "render/tracers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lanecast::detail {

namespace {

// A distinct, stable colour per id: hue stepped by the golden ratio, full saturation.
Color id_color(int id) {
    const double h = std::fmod(0.61803398874989484 * (id + 1), 1.0) * 6;
    const int sector = int(h);
    const auto f = float(h - sector);
    switch (sector) {
        case 0: return {1, f, 0};
        case 1: return {1 - f, 1, 0};
        case 2: return {0, 1, f};
        case 3: return {0, 1 - f, 1};
        case 4: return {f, 0, 1};
        default: return {1, 0, 1 - f};
    }
}

// Unit outward normal at the hit of pixel (r, c), mapped from [−1, 1] to [0, 1].
Color normal_color(const Scene::Impl& m, const ViewPlane& vp, const Camera& cam, int r, int c, int id, double t) {
    double nx, ny, nz;
    if (m.is_sphere(std::size_t(id))) {
        const SphereDesc s = m.sphere(std::size_t(id));
        // The hit point o + t d of the pixel's ray (orthographic: d = (0, 0, −1)).
        Ray<double> ray{vp.pixel_size * (c - 0.5 * vp.hres + 0.5), vp.pixel_size * (r - 0.5 * vp.vres + 0.5), vp.zw, 0, 0, -1};
        if (cam.projection == Projection::pinhole) ray = pinhole_ray<double>(cam.pinhole, vp, r, c);
        nx = (ray.ox + t * ray.dx - s.center.x) / s.radius;
        ny = (ray.oy + t * ray.dy - s.center.y) / s.radius;
        nz = (ray.oz + t * ray.dz - s.center.z) / s.radius;
    } else {
        const PlaneDesc& p = m.plane(std::size_t(id));
        nx = p.normal.x, ny = p.normal.y, nz = p.normal.z;
    }
    auto map = [](double v) { return float(std::clamp(0.5 * (v + 1), 0.0, 1.0)); };
    return {map(nx), map(ny), map(nz)};
}

}  // namespace

void shade(const Scene::Impl& m, const ViewPlane& vp, const Camera& cam, Tracer tracer, int threads, Frame& f) {
    if (tracer == Tracer::colour) {  // the common case: one table lookup per pixel
        const Color* palette = m.palette.data();
        const std::size_t n = f.id.size();
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
        for (std::size_t i = 0; i < n; ++i) f.rgb[i] = palette[f.id[i] + 1];
        return;
    }
    double tmin = std::numeric_limits<double>::infinity(), tmax = -tmin;
    if (tracer == Tracer::depth)
        for (std::size_t i = 0; i < f.id.size(); ++i)
            if (f.id[i] >= 0) tmin = std::min(tmin, f.t[i]), tmax = std::max(tmax, f.t[i]);
    const double span = tmax > tmin ? tmax - tmin : 1;
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
    for (int r = 0; r < f.vres; ++r) {
        for (int c = 0; c < f.hres; ++c) {
            const std::size_t px = std::size_t(r) * std::size_t(f.hres) + std::size_t(c);
            const int id = f.id[px];
            if (id < 0) {
                f.rgb[px] = m.background;
                continue;
            }
            switch (tracer) {
                case Tracer::colour: break;  // handled above
                case Tracer::depth: {
                    const auto g = float(1 - 0.9 * (f.t[px] - tmin) / span);  // near white, far 10% grey
                    f.rgb[px] = {g, g, g};
                    break;
                }
                case Tracer::normal: f.rgb[px] = normal_color(m, vp, cam, r, c, id, f.t[px]); break;
                case Tracer::id: f.rgb[px] = id_color(id); break;
            }
        }
    }
}

}  // namespace lanecast::detail
