#pragma once
/// \file quadratic.hpp
/// The two ray–sphere quadratic formulations of docs/design.md §6, in plain scalar code.
/// f = o − c_sphere, d = ray direction, r = radius. Every expression is evaluated in the
/// order written (no fused multiply-add: -ffp-contract=off), dot products as in vector3d.hpp.
#include <scalar_ref/ref_math.hpp>
#include <scalar_ref/vector3d.hpp>

#include <initializer_list>
#include <utility>

namespace scalar_ref {

/// Which formula Sphere::hit uses.
enum class Quadratic {
    stable,    ///< Ray Tracing Gems ch. 7 (Haines, Günther, Akenine-Möller 2019), eqs. 7–10 (default)
    textbook,  ///< the chapter's Listing 3.6, literally
};

/// The candidate roots of one ray–sphere test. `real` is false when the formulation
/// declares a miss before computing roots; otherwise t0 is tried first, then t1
/// (t0 ≤ t1 whenever both are numbers; either may be NaN or ±inf, which acceptance rejects).
template <class Real>
struct SphereRoots {
    bool real = false;  ///< the formulation found (possibly non-finite) candidate roots
    Real t0 = 0;        ///< smaller root, tried first
    Real t1 = 0;        ///< larger root, tried second
};

/// Listing 3.6: a = d·d, b = (2f)·d, c = f·f − r², disc = b² − (4a)c, e = √disc,
/// t = (−b ∓ e)/(2a). disc < 0 is a miss; disc = 0 (tangent) gives t0 = t1; a NaN disc
/// passes the test as in the book and yields NaN roots, which are then rejected.
template <class Real>
[[nodiscard]] SphereRoots<Real> textbook_roots(const Vector3D<Real>& f, const Vector3D<Real>& d, Real r) {
    const Real a = d * d;
    const Real b = Real(2) * f * d;
    const Real c = f * f - r * r;
    const Real disc = b * b - Real(4) * a * c;
    if (disc < Real(0)) return {};
    const Real e = ref_sqrt(disc);
    const Real denom = Real(2) * a;
    return {true, (-b - e) / denom, (-b + e) / denom};
}

/// sign(x) = 1 if x > 0 else −1 (so sign(±0) = −1), as docs/design.md §6 defines it.
template <class Real>
[[nodiscard]] Real rtg_sign(Real x) { return x > Real(0) ? Real(1) : Real(-1); }

/// Ray Tracing Gems ch. 7, eqs. 7–10: a = d·d; b′ = −(f·d); l = f + (b′/a)d;
/// Δ = r² − l·l (perpendicular form, eq. 7); c = f·f − r²; q = b′ + sign(b′)·√(aΔ) (eq. 10);
/// roots c/q and q/a, swapped so that the smaller comes first.
///
/// Guards, each a documented departure from the bare formulas:
/// - !(Δ ≥ 0) is a miss (Δ < 0 per the paper; NaN Δ also misses).
/// - c = +inf (|f|² overflowed) is a miss: c/q would be ±inf and only the exit root q/a
///   would survive; docs/design.md §6 allows a miss or the entry root, never the exit root.
/// - q = 0. If b′ > 0 then q ≥ b′ > 0. If b′ ≤ 0 then q = b′ − √(aΔ) ≤ b′, and subtracting
///   a non-negative number from a negative one stays negative, so q = 0 exactly when
///   b′ = ±0 and aΔ = 0. Then c/q is 0/0 (or ±inf if aΔ underflowed). With b′ = 0 the exact
///   roots (b′ ± √(aΔ))/a are ±√(Δ/a); for Δ = 0 that is the double root t = 0: the origin is
///   the tangent point (rejected by any epsilon ≥ 0). We return −√(Δ/a), +√(Δ/a), which is
///   also right when only the product aΔ underflowed.
template <class Real>
[[nodiscard]] SphereRoots<Real> stable_roots(const Vector3D<Real>& f, const Vector3D<Real>& d, Real r) {
    const Real a = d * d;
    const Real bp = -(f * d);
    const Vector3D<Real> l = f + (bp / a) * d;
    const Real delta = r * r - l * l;
    const Real c = f * f - r * r;
    if (!(delta >= Real(0))) return {};
    if (!(c < ref_infinity<Real>())) return {};
    const Real q = bp + rtg_sign(bp) * ref_sqrt(a * delta);
    if (q == Real(0)) {
        const Real h = ref_sqrt(delta / a);
        return {true, -h, h};
    }
    Real t0 = c / q;
    Real t1 = q / a;
    if (t1 < t0) std::swap(t0, t1);
    return {true, t0, t1};
}

}  // namespace scalar_ref
