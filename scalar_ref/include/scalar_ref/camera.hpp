#pragma once
/// \file camera.hpp
/// The book's Camera base (Suffern ch. 8, Listings 8.1, 8.2): eye, look-at point, up vector
/// and the orthonormal frame u, v, w, with a virtual render_scene.
#include <scalar_ref/ref_math.hpp>
#include <scalar_ref/render_output.hpp>
#include <scalar_ref/vector3d.hpp>

#include <stdexcept>

namespace scalar_ref {

template <class Real>
class World;

/// Cross product a × b (the book's operator^).
template <class Real>
[[nodiscard]] constexpr Vector3D<Real> operator^(const Vector3D<Real>& a, const Vector3D<Real>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// v / |v| (the book's normalize, a divide by the length).
template <class Real>
[[nodiscard]] Vector3D<Real> normalized(const Vector3D<Real>& v) {
    return v / ref_sqrt(v.len_squared());
}

/// A camera at `eye` looking at `lookat` with the up vector `up`; compute_uvw derives the frame.
template <class Real>
class Camera {
public:
    virtual ~Camera() = default;

    /// Renders the world through this camera: one hit record and display bytes per pixel of w.vp.
    [[nodiscard]] virtual RenderOutput<Real> render_scene(const World<Real>& world) const = 0;

    /// Listing 8.2: w = (eye − lookat)/|eye − lookat|, u = (up × w)/|up × w|, v = w × u.
    /// The book special-cases a vertical view; here (docs/design.md §13) a degenerate camera is
    /// refused instead: throws std::invalid_argument if eye = lookat or up × w = 0.
    void compute_uvw() {
        const Vector3D<Real> g = eye - lookat;
        if (g.len_squared() == Real(0)) throw std::invalid_argument("scalar_ref: camera eye equals lookat");
        w = normalized(g);
        const Vector3D<Real> c = up ^ w;
        if (c.len_squared() == Real(0)) throw std::invalid_argument("scalar_ref: camera up is zero or parallel to w");
        u = normalized(c);
        v = w ^ u;
    }

    /// Sets the eye point.
    void set_eye(const Point3D<Real>& p) { eye = p; }
    /// Sets the look-at point.
    void set_lookat(const Point3D<Real>& p) { lookat = p; }
    /// Sets the up vector.
    void set_up_vector(const Vector3D<Real>& a) { up = a; }
    /// The eye point.
    [[nodiscard]] const Point3D<Real>& get_eye() const { return eye; }
    /// The frame, valid after compute_uvw.
    [[nodiscard]] const Vector3D<Real>& get_u() const { return u; }
    [[nodiscard]] const Vector3D<Real>& get_v() const { return v; }
    [[nodiscard]] const Vector3D<Real>& get_w() const { return w; }

protected:
    Camera() = default;
    Camera(const Camera&) = default;
    Camera& operator=(const Camera&) = default;

    Point3D<Real> eye{Real(0), Real(0), Real(500)};  ///< e
    Point3D<Real> lookat;                            ///< l
    Vector3D<Real> up{Real(0), Real(1), Real(0)};    ///< the up vector
    Vector3D<Real> u, v, w;                          ///< the frame (compute_uvw)
};

}  // namespace scalar_ref
