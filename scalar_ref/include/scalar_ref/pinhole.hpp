#pragma once
/// \file pinhole.hpp
/// The book's Pinhole camera (Suffern ch. 8, Listings 8.3–8.5): view-plane distance d and zoom.
#include <scalar_ref/camera.hpp>
#include <scalar_ref/ray.hpp>
#include <scalar_ref/world.hpp>

namespace scalar_ref {

/// Rays from the eye through the view plane at distance d along −w; pixels of size s/zoom.
template <class Real>
class Pinhole : public Camera<Real> {
public:
    /// Eye (0, 0, 500), lookat (0, 0, 0), up (0, 1, 0), d = 400, zoom 1 (docs/design.md §13).
    Pinhole() = default;

    /// Sets the view-plane distance d.
    void set_view_distance(Real dist) { d = dist; }
    /// Sets the zoom factor.
    void set_zoom(Real z) { zoom = z; }

    /// Listing 8.4: x u + y v − d w, normalized.
    [[nodiscard]] Vector3D<Real> ray_direction(Real x, Real y) const {
        return normalized(x * this->u + y * this->v - d * this->w);
    }

    /// Listing 8.5 with one sample per pixel: s′ = s / zoom; pixel (r, c) casts the ray from the
    /// eye through x = s′((c − hres/2) + 0.5), y = s′((r − vres/2) + 0.5). The frame must have
    /// been computed (compute_uvw). Throws std::invalid_argument if hres or vres ≤ 0, d or
    /// zoom is not > 0, or the world has no tracer.
    [[nodiscard]] RenderOutput<Real> render_scene(const World<Real>& world) const override {
        const ViewPlane& vp = world.vp;
        if (vp.hres <= 0 || vp.vres <= 0) throw std::invalid_argument("scalar_ref: hres and vres must be > 0");
        if (!(d > Real(0)) || !(zoom > Real(0))) throw std::invalid_argument("scalar_ref: d and zoom must be > 0");
        if (!world.tracer_ptr) throw std::invalid_argument("scalar_ref: World has no tracer");
        RenderOutput<Real> out = world.blank_output();
        const Real s = static_cast<Real>(vp.s) / zoom;
        Ray<Real> ray;
        ray.o = this->eye;
        for (int r = 0; r < vp.vres; r++)
            for (int c = 0; c < vp.hres; c++) {
                const Real x = s * ((Real(c) - Real(vp.hres) / Real(2)) + Real(0.5));
                const Real y = s * ((Real(r) - Real(vp.vres) / Real(2)) + Real(0.5));
                ray.d = ray_direction(x, y);
                world.record_pixel(r, c, ray, out);
            }
        return out;
    }

private:
    Real d = 400;    ///< view-plane distance
    Real zoom = 1;   ///< zoom factor
};

}  // namespace scalar_ref
