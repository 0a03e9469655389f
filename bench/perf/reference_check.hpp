#pragma once
/// \file reference_check.hpp
/// Is an engine's hit an acceptable answer, given the double scalar reference's? (DESIGN.md §7)
/// Ids must agree except inside the ambiguity bands (near-tangent rays, near-equal t of two
/// objects, rays nearly parallel to a plane); where ids agree, t must agree within a bound.
#include <scalar_ref/world.hpp>

#include <cstdint>
#include <string>

namespace lanecast::bench {

/// Bounds relative to the ray's scale S = |o| + |t*·d| + 1.
struct Tolerance {
    double t_rel;  ///< |t − t*| ≤ t_rel·S when the ids agree; near-tie when the two objects' t differ by less
    double band;   ///< near-tangent: |l² − r²| ≤ band·(|f| + r)² (l = distance of the centre to the line)
};

/// Float engines (the kernel's float path, Embree): ~100 ulp of S for t. The band is wide
/// enough for Embree's textbook-style discriminant, whose error is ~u·|f|².
inline constexpr Tolerance kFloatTolerance{1e-4, 1e-5};
/// The kernel's double path against the double reference (same formulation: a few ulp).
inline constexpr Tolerance kDoubleTolerance{1e-10, 1e-12};

/// The reference's answer for one ray.
struct RefHit {
    std::int32_t id = -1;
    double t = 0;
};

/// hit_bare_bones_objects on `ray`, as (id, t).
[[nodiscard]] RefHit reference_hit(const scalar_ref::World<double>& w, const scalar_ref::Ray<double>& ray);

/// Empty if the engine's (id, t) is acceptable for `ray` whose reference answer is `ref`,
/// else a one-line description ("engine id 3 t 12.5, reference id 4 t 12.25").
[[nodiscard]] std::string check_hit(const scalar_ref::World<double>& w, const scalar_ref::Ray<double>& ray,
                                    const RefHit& ref, std::int32_t id, double t, const Tolerance& tol);

}  // namespace lanecast::bench
