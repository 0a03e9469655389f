#pragma once
/// \file evaluate.hpp
/// A family with its quad references, and one kernel variant (formulation, ISA, path)
/// judged on all of it. References are computed once per family and precision and reused
/// for every variant (they depend on the T-rounded inputs only).
#include <numerics/error_stats.hpp>
#include <numerics/families.hpp>
#include <numerics/paths.hpp>

#include <vector>

namespace numerics {

/// A family and refs[k], the quad reference of family.cases[k] in precision T.
/// Movable, not copyable: the references point into `family.cases`.
template <class T>
struct ReferencedFamily {
    Family family;
    std::vector<QuadReference<T>> refs;

    ReferencedFamily() = default;
    ReferencedFamily(ReferencedFamily&&) noexcept = default;
    ReferencedFamily& operator=(ReferencedFamily&&) noexcept = default;
    ReferencedFamily(const ReferencedFamily&) = delete;
    ReferencedFamily& operator=(const ReferencedFamily&) = delete;
};

/// Draws `info` in `mode` from `seed` and computes every case's reference in precision T,
/// or fails with a one-line message (a case whose scene does not build).
template <class T>
[[nodiscard]] lanecast::Expected<ReferencedFamily<T>> reference(const FamilyInfo& info, Mode mode, std::uint64_t seed);

/// What the kernel returned for each case (hits[k][i] for ray i of case k).
template <class T>
using FamilyHits = std::vector<std::vector<lanecast::Hit<T>>>;

/// Casts every case through `path` with formulation `q` on `isa` and judges each ray.
/// Fails with a one-line message if a scene does not build or the path refuses the rays.
/// With `hits`, the raw answers are returned too (for bitwise comparisons between variants).
template <class T>
[[nodiscard]] lanecast::Expected<ErrorStats> evaluate(const ReferencedFamily<T>& f, lanecast::Quadratic q,
                                                      lanecast::Isa isa, Path path, FamilyHits<T>* hits = nullptr);

}  // namespace numerics
