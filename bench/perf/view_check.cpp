#include "view_check.hpp"

#include "reference_render.hpp"

#include <cmath>
#include <limits>

namespace lanecast::bench {

scalar_ref::Pinhole<double> reference_camera(const PinholeCamera& c) {
    scalar_ref::Pinhole<double> p;
    p.set_eye({c.eye.x, c.eye.y, c.eye.z});
    p.set_lookat({c.look_at.x, c.look_at.y, c.look_at.z});
    p.set_up_vector({c.up.x, c.up.y, c.up.z});
    p.set_view_distance(c.distance);
    p.set_zoom(c.zoom);
    p.compute_uvw();
    return p;
}

namespace {

/// Pixel (r, c)'s ray as the engine casts it (pinhole_ray<T>, widened exactly), or a message if
/// its direction is more than 32 units of T's rounding from the reference camera's (computed in
/// double): that catches any mistake in the camera's geometry, which costs far more.
template <class T>
std::string engine_ray(const PinholeCamera& c, const scalar_ref::Pinhole<double>& cam, const ViewPlane& vp, int r,
                       int col, scalar_ref::Ray<double>& out) {
    const Ray<T> e = pinhole_ray<T>(c, vp, r, col);
    out = scalar_ref::Ray<double>({e.ox, e.oy, e.oz}, {e.dx, e.dy, e.dz});
    const double px = vp.pixel_size / c.zoom;
    const double x = px * ((double(col) - double(vp.hres) / 2) + 0.5), y = px * ((double(r) - double(vp.vres) / 2) + 0.5);
    const auto gap = out.d - cam.ray_direction(x, y);
    if (std::sqrt(gap * gap) <= 32 * std::numeric_limits<T>::epsilon()) return {};
    return "pinhole_ray differs from the reference camera's ray by " + std::to_string(std::sqrt(gap * gap));
}

}  // namespace

std::string check_pinhole(const BenchScene& s, const ViewPlane& vp, const PinholeCamera& c, const Frame& f,
                          const Tolerance& tol) {
    const scalar_ref::Pinhole<double> cam = reference_camera(c);
    const std::size_t n = std::size_t(vp.hres) * std::size_t(vp.vres);
    const std::size_t stride = reference_stride(vp, s.scene.size());
    std::size_t failures = 0, checked = 0;
    std::string first;
    for (std::size_t i = 0; i < n; i += stride, ++checked) {
        const int r = int(i / std::size_t(vp.hres)), col = int(i % std::size_t(vp.hres));
        scalar_ref::Ray<double> ray;
        std::string why = tol.is_float ? engine_ray<float>(c, cam, vp, r, col, ray) : engine_ray<double>(c, cam, vp, r, col, ray);
        if (why.empty()) why = check_hit(*s.world, ray, reference_hit(*s.world, ray), f.id[i], f.t[i], tol);
        if (!why.empty() && failures++ == 0) first = "pixel " + std::to_string(i) + ": " + why;
    }
    if (failures == 0) return {};
    return first + " (" + std::to_string(failures) + " of " + std::to_string(checked) + " sampled pixels fail)";
}

std::string check_view(const BenchScene& s, const ViewPlane& vp, const Camera& camera, const Frame& f,
                       const Tolerance& tol) {
    if (camera.projection == Projection::pinhole) return check_pinhole(s, vp, camera.pinhole, f, tol);
    const ReferenceFrame ref = reference_frame(s, vp, reference_stride(vp, s.scene.size()));
    return check_frame(s, vp, ref, f, display(f, vp.gamma), tol);
}

}  // namespace lanecast::bench
