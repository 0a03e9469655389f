#pragma once
/// \file sphere.hpp
/// The chapter's Sphere (Listing 3.6) with a choice of quadratic formulation (docs/design.md §6).
#include <scalar_ref/geometric_object.hpp>
#include <scalar_ref/quadratic.hpp>

#include <initializer_list>

namespace scalar_ref {

/// A sphere with centre, radius and formulation (stable by default). Radius is used as
/// given (the kernel validates r finite and > 0; this reference does not).
template <class Real>
class Sphere : public GeometricObject<Real> {
public:
    /// Unit sphere at the origin.
    Sphere() = default;
    /// Sphere at `c` with radius `r`, formulation `q`.
    Sphere(const Point3D<Real>& c, Real r, Quadratic q = Quadratic::stable) : center(c), radius(r), quadratic(q) {}

    /// Tries the smaller root, then the larger (docs/design.md §5: the smaller if accepted, else
    /// the larger); for the accepted one writes tmin = t, sr.normal = (f + t d)/r and
    /// sr.local_hit_point = o + t d, per candidate as in the book.
    /// With the interval t_lo < t < t_hi (docs/design.md §14) in place of epsilon < t < +inf.
    bool hit(const Ray<Real>& ray, Real t_lo, Real t_hi, Real& tmin, ShadeRec<Real>& sr) const override {
        if (!shadow_hit(ray, t_lo, t_hi, tmin)) return false;
        const Vector3D<Real> f = ray.o - center;
        sr.normal = (f + tmin * ray.d) / radius;
        sr.local_hit_point = ray.o + tmin * ray.d;
        return true;
    }
    using GeometricObject<Real>::hit;

    /// The root hit would accept (smaller root first, then larger), without shading.
    bool shadow_hit(const Ray<Real>& ray, Real t_lo, Real t_hi, Real& tmin) const override {
        const Vector3D<Real> f = ray.o - center;
        const SphereRoots<Real> roots =
            quadratic == Quadratic::textbook ? textbook_roots(f, ray.d, radius) : stable_roots(f, ray.d, radius);
        if (!roots.real) return false;
        for (const Real t : {roots.t0, roots.t1}) {
            if (this->accepted(t, t_lo, t_hi)) {
                tmin = t;
                return true;
            }
        }
        return false;
    }

    /// Sets the centre.
    void set_center(const Point3D<Real>& c) { center = c; }
    /// Sets the centre to (x, y, z).
    void set_center(Real x, Real y, Real z) { center = Point3D<Real>(x, y, z); }
    /// Sets the centre to (a, a, a) (the book's set_center(0.0)).
    void set_center(Real a) { center = Point3D<Real>(a); }
    /// Sets the radius.
    void set_radius(Real r) { radius = r; }
    /// Selects the formulation.
    void set_quadratic(Quadratic q) { quadratic = q; }

    /// The centre.
    [[nodiscard]] const Point3D<Real>& get_center() const { return center; }
    /// The radius.
    [[nodiscard]] Real get_radius() const { return radius; }
    /// The formulation.
    [[nodiscard]] Quadratic get_quadratic() const { return quadratic; }

private:
    Point3D<Real> center;                    ///< c
    Real radius = 1;                         ///< r
    Quadratic quadratic = Quadratic::stable;  ///< which root formula hit uses
};

}  // namespace scalar_ref
