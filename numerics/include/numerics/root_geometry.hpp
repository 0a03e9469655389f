#pragma once
/// \file root_geometry.hpp
/// What the metrics need to know about one object and one ray, in quad from the T-rounded
/// inputs: the exact roots (to quad accuracy), the error scales and the ambiguity bands.
/// Sphere roots come from the centre's perpendicular distance l* to the ray's line,
/// t = tc ∓ √((r − l*)(r + l*)/(d·d)) with tc = −f·d/(d·d), which quad resolves far beyond
/// T's rounding for every family (|f| ≤ 1e24, so the cancellation in f + tc·d costs quad
/// at most 1e-10 of r).
#include <scalar_ref/vector3d.hpp>

namespace numerics {

using quad = __float128;
using QVec = scalar_ref::Vector3D<quad>;

/// One object as precision T stores it, widened to quad.
struct QuadObject {
    bool is_sphere = true;
    QVec c;      ///< sphere centre
    quad r = 0;  ///< sphere radius
    QVec a, n;   ///< plane point and normal
};

/// One object against one ray (see verdict.hpp for how the bands are used). L, the length
/// the rounding works at, is |f| + r for a sphere (everything is computed from f) and
/// |a − o| + |t·d| for a plane (the numerator, and the relative error of d·n times t).
struct RootGeometry {
    bool real = false;      ///< sphere: the line meets it (l* ≤ r); plane: d·n ≠ 0
    quad lo = 0, hi = 0;    ///< sphere roots lo ≤ hi; plane: both the one root
    quad accepted = 0;      ///< the root the acceptance rule takes for this object alone, or +inf
    quad reach = 0;         ///< how far rounding in T can move a root along the ray (length): 8u·L·kappa
    quad metric_scale = 0;  ///< S of the normalized error
    quad kappa = 1;         ///< condition factor of t: 1 + l*/√(r² − l*²) (sphere), 1/|d̂·n| (plane)
    bool tangent = false;   ///< sphere tangency band, or plane parallel band
    bool near_eps = false;  ///< a root within `reach` of epsilon
    bool overflow = false;  ///< |f|² beyond T's largest finite value (spheres)
    /// Sphere: a(r² − l*²) ≤ 16u(f·d)², where textbook's discriminant b² − 4ac = 4a(r² − l*²)
    /// is below its own rounding error: b² and 4ac each carry a few u of b² = 4(f·d)² and
    /// nearly cancel, so the error reaches ~16u·b². Inside, textbook may return either root.
    bool cancels = false;
};

/// `obj` against the ray o + t d with acceptance epsilon `eps`; u, the bands and the
/// overflow limit are those of precision T.
template <class T>
[[nodiscard]] RootGeometry measure(const QuadObject& obj, const QVec& o, const QVec& d, quad eps) noexcept;

}  // namespace numerics
