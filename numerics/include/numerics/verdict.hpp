#pragma once
/// \file verdict.hpp
/// The per-ray metrics of docs/design.md §8, kernel hit against the quad reference, with u the
/// unit roundoff of T (2^-24 float, 2^-53 double) and every quantity computed in quad:
/// - scale-normalized error |t − t*|·|d| / (u·S), S = |o| + |c| + r (planes: |o| + |a| + |t*·d|,
///   the last term added so that a correctly rounded t far along a grazing ray scores ≤ 1);
/// - conditioned error: the same divided by the condition factor kappa of t (root_geometry.hpp)
///   — 1 + l*/√(r² − l*²) for a sphere (unbounded at tangency), 1/|d̂·n| for a plane (the
///   rounding of d·n alone moves a grazing t by u/|d̂·n|);
/// - ulp distance from t to round_T(t*); relative error |t − t*| / t*;
/// - misclassification: a different object, hit/miss or root than the reference, unless an
///   ambiguity band explains it (see below);
/// - hard failures: NaN or inf reported as a hit, t ≤ epsilon returned, the exit root
///   returned while the entry root is valid, a hit on a ray with NaN/inf/zero input, a result
///   that is neither a hit nor a clean miss (id out of range, or id −1 with t ≠ +inf).
///
/// Ambiguity bands. reach = 8u·L·kappa is how far rounding in T can move a root along the
/// ray (root_geometry.hpp: L = |f| + r for a sphere, |a − o| + |t·d| for a plane).
/// - sphere tangency: |l* − r| ≤ 8u(|f| + r), l* the distance of the centre from the ray's
///   line (docs/design.md §8); a plane nearly parallel to the ray: |d·n| ≤ 8u|d|;
/// - a root within reach of epsilon (an origin within rounding of a surface): the kernel may
///   accept it if its t is that root within reach, or reject it;
/// - two objects whose roots are within the sum of their reaches: either may win;
/// - a root T cannot hold (|f|² or t* beyond T's range, docs/design.md §6): the kernel may miss it.
/// Error statistics skip hits inside the tangency or parallel band, where t itself is
/// ill-conditioned, and hits on a different root than the reference's.
#include <numerics/quad_reference.hpp>

#include <string>

namespace numerics {

/// Hard-failure kinds, as bits of Verdict::hard.
enum Hard : unsigned {
    kNonFiniteHit = 1u,   ///< id ≥ 0 with t NaN or ±inf
    kBehindEpsilon = 2u,  ///< id ≥ 0 with t ≤ epsilon
    kExitRoot = 4u,       ///< the far root while the quad reference's entry root is valid
    kInvalidRayHit = 8u,  ///< a hit for a ray with a NaN/inf component or zero direction
    kMalformed = 16u,     ///< id out of range, or a miss whose t is not +inf
};
inline constexpr int kHardKinds = 5;
/// "nonfinite-hit", "behind-epsilon", "exit-root", "invalid-ray-hit", "malformed" for bit k.
[[nodiscard]] const char* hard_name(int k) noexcept;

/// What one kernel answer is worth against the reference.
struct Verdict {
    bool compared = false;       ///< same object and root as the reference, outside the bands: errors below are set
    double error = 0;            ///< scale-normalized t error
    double conditioned = 0;      ///< error / kappa: what is left once the problem's conditioning is divided out
    double kappa = 1;            ///< the condition factor of t for the reference's object (root_geometry.hpp)
    double ulps = 0;             ///< ulp distance to round_T(t*)
    double rel = 0;              ///< |t − t*| / t*
    bool ambiguous = false;      ///< differs from the reference, explained by a band
    bool misclassified = false;  ///< differs from the reference, outside every band
    unsigned hard = 0;           ///< Hard bits
};

/// Judges the kernel's answer `got` for ray `i` of `ref`.
template <class T>
[[nodiscard]] Verdict judge(const QuadReference<T>& ref, std::size_t i, const lanecast::Hit<T>& got);

/// One line naming the ray (case seed, note, ray index, packet lane, inputs), the kernel's
/// and the reference's answers and what is wrong — for failure messages.
template <class T>
[[nodiscard]] std::string describe(const QuadReference<T>& ref, std::size_t i, const lanecast::Hit<T>& got,
                                   const Verdict& v);

}  // namespace numerics
