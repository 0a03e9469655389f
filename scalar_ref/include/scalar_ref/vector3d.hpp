#pragma once
/// \file vector3d.hpp
/// The chapter's Vector3D, Point3D and Normal as one template (they differ only in meaning here).
/// Evaluation order is the obvious left-to-right one, written out so that rounding is fixed:
/// a·b = (ax·bx + ay·by) + az·bz.
namespace scalar_ref {

/// A 3-vector of `Real` with the book's operators; `a * b` between two vectors is the dot product.
template <class Real>
struct Vector3D {
    Real x = 0, y = 0, z = 0;  ///< components, zero by default

    /// The zero vector.
    constexpr Vector3D() = default;
    /// (a, a, a).
    constexpr explicit Vector3D(Real a) : x(a), y(a), z(a) {}
    /// (x, y, z).
    constexpr Vector3D(Real x_, Real y_, Real z_) : x(x_), y(y_), z(z_) {}

    /// Component-wise negation.
    [[nodiscard]] constexpr Vector3D operator-() const { return {-x, -y, -z}; }
    /// Component-wise sum.
    [[nodiscard]] constexpr Vector3D operator+(const Vector3D& v) const { return {x + v.x, y + v.y, z + v.z}; }
    /// Component-wise difference.
    [[nodiscard]] constexpr Vector3D operator-(const Vector3D& v) const { return {x - v.x, y - v.y, z - v.z}; }
    /// Vector times scalar, each component multiplied.
    [[nodiscard]] constexpr Vector3D operator*(Real a) const { return {x * a, y * a, z * a}; }
    /// Vector over scalar: each component divided (not multiplied by 1/a).
    [[nodiscard]] constexpr Vector3D operator/(Real a) const { return {x / a, y / a, z / a}; }
    /// Dot product (the book's notation): (x·v.x + y·v.y) + z·v.z.
    [[nodiscard]] constexpr Real operator*(const Vector3D& v) const { return x * v.x + y * v.y + z * v.z; }
    /// Squared length, this · this.
    [[nodiscard]] constexpr Real len_squared() const { return x * x + y * y + z * z; }
    /// Exact component-wise equality (NaN ≠ NaN).
    [[nodiscard]] constexpr bool operator==(const Vector3D& v) const { return x == v.x && y == v.y && z == v.z; }
};

/// Scalar times vector: (a·x, a·y, a·z).
template <class Real>
[[nodiscard]] constexpr Vector3D<Real> operator*(Real a, const Vector3D<Real>& v) {
    return {a * v.x, a * v.y, a * v.z};
}

/// A point (the book's Point3D); same arithmetic as Vector3D.
template <class Real>
using Point3D = Vector3D<Real>;

/// A surface normal (the book's Normal); same arithmetic as Vector3D.
template <class Real>
using Normal = Vector3D<Real>;

}  // namespace scalar_ref
