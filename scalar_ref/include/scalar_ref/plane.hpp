#pragma once
/// \file plane.hpp
/// The chapter's Plane (Listings 3.4, 3.5) in point–normal form, eq. 3.4.
#include <scalar_ref/geometric_object.hpp>

namespace scalar_ref {

/// A plane through `point` with normal `normal`, stored AS GIVEN: the caller passes a
/// normal that is already normalized if it wants the kernel's numbers (the kernel
/// normalizes at build; pass the same normalized vector to both).
template <class Real>
class Plane : public GeometricObject<Real> {
public:
    /// The plane y = 0 with normal (0, 1, 0).
    Plane() : point(), normal(Real(0), Real(1), Real(0)) {}
    /// The plane through `p` with normal `n` (not normalized here).
    Plane(const Point3D<Real>& p, const Normal<Real>& n) : point(p), normal(n) {}

    /// t = ((a − o)·n) / (d·n), eq. 3.4, evaluated in that order (difference, dot, dot, divide).
    /// A parallel ray (d·n = ±0) gives ±inf and a ray in the plane gives 0/0 = NaN; both
    /// fail the acceptance test, so no special case is needed (as the chapter argues).
    /// With the interval t_lo < t < t_hi (docs/design.md §14).
    bool hit(const Ray<Real>& ray, Real t_lo, Real t_hi, Real& tmin, ShadeRec<Real>& sr) const override {
        if (!shadow_hit(ray, t_lo, t_hi, tmin)) return false;
        sr.normal = normal;
        sr.local_hit_point = ray.o + tmin * ray.d;
        return true;
    }
    using GeometricObject<Real>::hit;

    /// The same root as hit, without shading.
    bool shadow_hit(const Ray<Real>& ray, Real t_lo, Real t_hi, Real& tmin) const override {
        const Real t = ((point - ray.o) * normal) / (ray.d * normal);
        if (!this->accepted(t, t_lo, t_hi)) return false;
        tmin = t;
        return true;
    }

    /// The point the plane passes through.
    [[nodiscard]] const Point3D<Real>& get_point() const { return point; }
    /// The stored normal.
    [[nodiscard]] const Normal<Real>& get_normal() const { return normal; }

private:
    Point3D<Real> point;   ///< a point on the plane (a in eq. 3.4)
    Normal<Real> normal;   ///< the normal n, as given
};

}  // namespace scalar_ref
