#pragma once
/// \file reference_check.hpp
/// Is an engine's hit an acceptable answer, given the double scalar reference's? (docs/design.md §7) The bounds are the equivalence suites' own (tests/bounds/accuracy_bounds.hpp): ids must
/// agree except inside the ambiguity bands of width lanecast::bounds::kBand; where ids agree,
/// t must agree within the suite's bound for the engine's precision, formulation and rays.
#include <lanecast/lanecast.hpp>
#include <scalar_ref/world.hpp>

#include <cstdint>
#include <string>

namespace lanecast::bench {

/// Which of the suites' bounds applies to an engine's answers.
struct Tolerance {
    bool is_float = false;                  ///< float engine against the double reference
    Quadratic quadratic = Quadratic::stable;  ///< the engine's sphere formulation
    /// Embree: a float engine whose own sphere test is textbook-style (b² − 4ac), so it gets
    /// the float textbook bounds whatever the kernel's formulation.
    [[nodiscard]] static Tolerance embree() { return {true, Quadratic::textbook}; }
};

/// The kernel's tolerance for precision `p` on a scene of formulation `q`.
[[nodiscard]] Tolerance kernel_tolerance(Precision p, Quadratic q);

/// The reference's answer for one ray.
struct RefHit {
    std::int32_t id = -1;
    double t = 0;
};

/// hit_bare_bones_objects on `ray`, as (id, t).
[[nodiscard]] RefHit reference_hit(const scalar_ref::World<double>& w, const scalar_ref::Ray<double>& ray);

/// Empty if the engine's (id, t) is acceptable for `ray` whose reference answer is `ref`,
/// else a one-line description ("t out of bounds (3.1 ulp > 2): engine id 3 t 12.5, ...").
/// Double engines: t within kGeneral* ulp, or for d = (0, 0, −1) within kOrtho* (stable: ulp of
/// |o − c| + r). Float engines: spheres |Δt|·|d| ≤ kMaxNormalized*·u·(|o| + |c| + r), planes
/// relative error ≤ kFloatVsDoubleRelative.max. Inside an ambiguity band (near-tangent, origin
/// on a surface, grazing plane: the suites' bands) any t of the same object and, between two
/// objects there, either id is acceptable.
[[nodiscard]] std::string check_hit(const scalar_ref::World<double>& w, const scalar_ref::Ray<double>& ray,
                                    const RefHit& ref, std::int32_t id, double t, const Tolerance& tol);

}  // namespace lanecast::bench
