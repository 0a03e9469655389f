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
/// coherent / stream) and 7 / 6 / 19 in double, p99.9 ≤ 3; over seeds 1..30 the stable max
/// reached 118 ulp with p99.9 still ≤ 3. Textbook: max 1 ulp for every seed (only the final
/// ×1/(2a) differs).
#include "tally.hpp"

#include <accuracy_bounds.hpp>

namespace lctest {

inline constexpr Bounds kGeneralStable{lanecast::bounds::kGeneralStable.max, lanecast::bounds::kGeneralStable.p999};
inline constexpr Bounds kGeneralTextbook{lanecast::bounds::kGeneralTextbook.max,
                                         lanecast::bounds::kGeneralTextbook.p999};

/// The bound for formulation q.
[[nodiscard]] inline const Bounds& general_bounds(lanecast::Quadratic q) {
    return q == lanecast::Quadratic::stable ? kGeneralStable : kGeneralTextbook;
}

}  // namespace lctest
