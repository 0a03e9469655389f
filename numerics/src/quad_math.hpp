#pragma once
// The few quad helpers the metrics use (libquadmath).
#include <numerics/root_geometry.hpp>

#include <quadmath.h>

#include <limits>

namespace numerics {

[[nodiscard]] inline quad qabs(quad x) noexcept { return fabsq(x); }
[[nodiscard]] inline quad qnorm(const QVec& v) noexcept { return sqrtq(v * v); }
[[nodiscard]] inline quad qinf() noexcept { return quad(std::numeric_limits<double>::infinity()); }
[[nodiscard]] inline bool qfinite(const QVec& v) noexcept {
    return finiteq(v.x) != 0 && finiteq(v.y) != 0 && finiteq(v.z) != 0;
}

}  // namespace numerics
