// The pinhole camera (docs/design.md §13, Suffern ch. 8): validation, its orthonormal frame,
// and the public pinhole_ray, which is the renderer's own ray generation.
#include "render/pinhole/pinhole_basis.hpp"

#include <algorithm>
#include <limits>

namespace lanecast {

namespace {

double dot(const Vec3& a, const Vec3& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(const Vec3& a, const Vec3& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 scaled(const Vec3& a, double k) noexcept { return {a.x * k, a.y * k, a.z * k}; }
bool finite(const Vec3& a) noexcept { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

// Up counts as parallel to w when the sine of their angle is below this: the basis u = up × w
// would then be dominated by rounding.
constexpr double kMinSine = 1e-9;

}  // namespace

std::string check_camera(const Camera& camera) {
    if (camera.projection == Projection::orthographic) return "";
    if (camera.projection != Projection::pinhole) return "camera: unknown projection";
    const PinholeCamera& c = camera.pinhole;
    if (!finite(c.eye)) return "camera: eye must be finite";
    if (!finite(c.look_at)) return "camera: look_at must be finite";
    if (!finite(c.up)) return "camera: up must be finite";
    if (!std::isfinite(c.distance) || !(c.distance > 0)) return "camera: distance must be finite and > 0";
    if (!std::isfinite(c.zoom) || !(c.zoom > 0)) return "camera: zoom must be finite and > 0";
    const Vec3 g{c.eye.x - c.look_at.x, c.eye.y - c.look_at.y, c.eye.z - c.look_at.z};
    const double len = std::sqrt(dot(g, g));
    if (len == 0) return "camera: eye equals look_at";
    if (!std::isfinite(len)) return "camera: eye - look_at overflows";
    const double up_len = std::sqrt(dot(c.up, c.up));
    if (up_len == 0) return "camera: up must be non-zero";
    if (!std::isfinite(up_len)) return "camera: up overflows";
    const Vec3 uw = cross(scaled(c.up, 1 / up_len), scaled(g, 1 / len));
    if (!(std::sqrt(dot(uw, uw)) > kMinSine)) return "camera: up is parallel to eye - look_at";
    return "";
}

namespace detail {

Frame3 pinhole_frame(const PinholeCamera& cam) noexcept {
    const Vec3 g{cam.eye.x - cam.look_at.x, cam.eye.y - cam.look_at.y, cam.eye.z - cam.look_at.z};
    const Vec3 w = scaled(g, 1 / std::sqrt(dot(g, g)));
    const Vec3 c = cross(cam.up, w);
    const Vec3 u = scaled(c, 1 / std::sqrt(dot(c, c)));
    return {u, cross(w, u), w};
}

std::string check_camera_for(const Camera& cam, const ViewPlane& vp, bool f32) {
    if (std::string err = check_camera(cam); !err.empty()) return err;
    if (cam.projection != Projection::pinhole || !f32) return "";
    const PinholeCamera& c = cam.pinhole;
    const double fmax = std::numeric_limits<float>::max();
    const double eye = std::max({std::fabs(c.eye.x), std::fabs(c.eye.y), std::fabs(c.eye.z)});
    const double reach = vp.pixel_size / c.zoom * std::max(1.0, 0.5 * std::max(vp.hres, vp.vres));
    if (eye > fmax || c.distance > fmax || !(reach <= fmax))
        return "camera: eye, distance or view-plane extent beyond float's range (render in double)";
    return "";
}

}  // namespace detail

template <class T>
Ray<T> pinhole_ray(const PinholeCamera& camera, const ViewPlane& vp, int row, int column) {
    const detail::PinholeBasis<T> b = detail::pinhole_basis<T>(camera, vp);
    T dx, dy, dz;
    detail::pinhole_direction(b, b.x_of(column), b.y_of(row), dx, dy, dz);
    const T inv = T(1) / std::sqrt((dx * dx + dy * dy) + dz * dz);
    return {b.ex, b.ey, b.ez, dx * inv, dy * inv, dz * inv};
}

template Ray<float> pinhole_ray<float>(const PinholeCamera&, const ViewPlane&, int, int);
template Ray<double> pinhole_ray<double>(const PinholeCamera&, const ViewPlane&, int, int);

}  // namespace lanecast
