#pragma once
/// \file equivalence_bounds.hpp
/// Bounds on the ulp distance of t to the same-precision reference outside the ambiguity band,
/// for general (non-orthographic) rays — shared by RayPacket, the stream (the same solve in
/// wider vectors) and CoherentPacket with a random shared direction.
///
/// The kernel multiplies by a hoisted 1/(d·d) where the reference divides by d·d, and takes
/// √(aΔ) as a hoisted √a times √Δ, so the two round differently; near the tangent band the
/// stable Δ = r² − |f + (b′/a)d|² amplifies that. Measured with the default seed (≈20k active
/// lanes per precision × ISA and entry point): stable max 3 / 9 / 7 ulp in float (packet /
/// coherent / stream) and 7 / 6 / 19 in double, p99.9 ≤ 3. Over seeds 1..30 (tests/seed_sweep,
/// every general entry point, epsilons 1e-6, 0 and 0.5): stable max 118 ulp in float (asserted
/// 256) and 35 in double (asserted 128), p99.9 ≤ 3 (asserted 4). Textbook: max 1 ulp for every
/// seed (only the final ×1/(2a) differs; asserted 2). Entry points share one bound per
/// precision: they run the same solve, and their maxima (26–118 in float) are one distribution's
/// tail sampled more or less deeply.
#include "tally.hpp"

#include <accuracy_bounds.hpp>

namespace lctest {

/// The bound for precision T and formulation q (accuracy_bounds.hpp).
template <class T>
[[nodiscard]] inline Bounds general_bounds(lanecast::Quadratic q) {
    const lanecast::bounds::ErrorBound& b = lanecast::bounds::general_bound<T>(q == lanecast::Quadratic::stable);
    return {b.max, b.p999};
}

}  // namespace lctest
