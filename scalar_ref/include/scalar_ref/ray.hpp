#pragma once
/// \file ray.hpp
/// The chapter's Ray (Listing 3.1): p = o + t d. d need not be unit length.
#include <scalar_ref/vector3d.hpp>

namespace scalar_ref {

/// A ray with public origin `o` and direction `d`; t is the parameter of p = o + t d.
template <class Real>
struct Ray {
    Point3D<Real> o;   ///< origin
    Vector3D<Real> d;  ///< direction (any length; zero, NaN or inf components make it miss)

    /// Origin (0,0,0), direction (0,0,1) as in the book's default constructor.
    constexpr Ray() : o(), d(Real(0), Real(0), Real(1)) {}
    /// Ray from `origin` along `dir`.
    constexpr Ray(const Point3D<Real>& origin, const Vector3D<Real>& dir) : o(origin), d(dir) {}
};

}  // namespace scalar_ref
