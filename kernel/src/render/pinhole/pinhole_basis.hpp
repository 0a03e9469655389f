#pragma once
// The pinhole camera's frame in precision T (docs/design.md §13, Suffern ch. 8): everything a
// pinhole render derives from the camera once per view. pinhole_ray (camera.cpp) and the
// pinhole hit pass both build their rays from this, so they cast the same rays bit for bit.
#include <lanecast/render.hpp>

#include <cmath>

namespace lanecast::detail {

/// Eye, basis and view-plane terms rounded to T; `scale` = s/z and the pixel offsets stay in
/// double until x and y are rounded (x_of / y_of).
template <class T>
struct PinholeBasis {
    T ex, ey, ez;     ///< the eye: every ray's origin
    T ux, uy, uz;     ///< u = (up × w)/|up × w|
    T vx, vy, vz;     ///< v = w × u
    T dwx, dwy, dwz;  ///< d·w, rounded from double
    double scale;     ///< s / zoom
    double hc, vc;    ///< hres/2 − 0.5 and vres/2 − 0.5

    /// x of column c, y of row r: (s/z)(c − hres/2 + 0.5), rounded to T once.
    [[nodiscard]] T x_of(int c) const noexcept { return T(scale * (double(c) - hc)); }
    [[nodiscard]] T y_of(int r) const noexcept { return T(scale * (double(r) - vc)); }
};

/// w, u, v in double (unit vectors). Precondition: check_camera accepted the camera.
struct Frame3 {
    Vec3 u, v, w;
};
[[nodiscard]] Frame3 pinhole_frame(const PinholeCamera& cam) noexcept;

template <class T>
[[nodiscard]] PinholeBasis<T> pinhole_basis(const PinholeCamera& cam, const ViewPlane& vp) noexcept {
    const Frame3 f = pinhole_frame(cam);
    const double d = cam.distance;
    return {T(cam.eye.x), T(cam.eye.y), T(cam.eye.z), T(f.u.x), T(f.u.y), T(f.u.z),
            T(f.v.x), T(f.v.y), T(f.v.z), T(d * f.w.x), T(d * f.w.y), T(d * f.w.z),
            vp.pixel_size / cam.zoom, 0.5 * vp.hres - 0.5, 0.5 * vp.vres - 0.5};
}

/// The unnormalized direction D = (x·u + y·v) − d·w of view-plane point (x, y), in T.
template <class T>
inline void pinhole_direction(const PinholeBasis<T>& b, T x, T y, T& dx, T& dy, T& dz) noexcept {
    dx = (x * b.ux + y * b.vx) - b.dwx;
    dy = (x * b.uy + y * b.vy) - b.dwy;
    dz = (x * b.uz + y * b.vz) - b.dwz;
}

/// Why `cam` cannot render in precision `f32 ? float : double`, or "" (check_camera, plus the
/// ranges float needs: eye, d·w and the view plane's extent (s/z)·max(hres, vres)/2).
[[nodiscard]] std::string check_camera_for(const Camera& cam, const ViewPlane& vp, bool f32);

}  // namespace lanecast::detail
