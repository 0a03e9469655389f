#pragma once
/// \file sampling.hpp
/// Seeded sampling for the case generators: draws that do not depend on the standard
/// library's distributions (std::uniform_real_distribution is implementation-defined), and
/// the few vector operations the generators need on lanecast::Vec3 (double).
#include <lanecast/vec3.hpp>

#include <cstdint>
#include <random>

namespace numerics {

/// a + b, a − b, s·a, a·b, a × b, |a|, a/|a|.
[[nodiscard]] lanecast::Vec3 add(const lanecast::Vec3& a, const lanecast::Vec3& b) noexcept;
[[nodiscard]] lanecast::Vec3 sub(const lanecast::Vec3& a, const lanecast::Vec3& b) noexcept;
[[nodiscard]] lanecast::Vec3 scale(double s, const lanecast::Vec3& a) noexcept;
[[nodiscard]] double dot(const lanecast::Vec3& a, const lanecast::Vec3& b) noexcept;
[[nodiscard]] lanecast::Vec3 cross(const lanecast::Vec3& a, const lanecast::Vec3& b) noexcept;
[[nodiscard]] double norm(const lanecast::Vec3& a) noexcept;
[[nodiscard]] lanecast::Vec3 unit(const lanecast::Vec3& a) noexcept;
/// A unit vector perpendicular to the unit vector `w` (any one, continuous away from ±z).
[[nodiscard]] lanecast::Vec3 perpendicular(const lanecast::Vec3& w) noexcept;

/// Deterministic random numbers from a 64-bit seed (std::mt19937_64, whose sequence the
/// standard fixes; the conversions to doubles are done here).
class Rng {
public:
    explicit Rng(std::uint64_t seed) : g_(seed) {}
    /// Uniform in [0, 1) with 53 random bits.
    [[nodiscard]] double uniform() noexcept { return double(g_() >> 11) * 0x1p-53; }
    /// Uniform in [lo, hi).
    [[nodiscard]] double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }
    /// 10^x with x uniform in [log10 lo, log10 hi): every decade equally likely. lo, hi > 0.
    [[nodiscard]] double log_uniform(double lo, double hi) noexcept;
    /// Uniform integer in [0, n). n > 0.
    [[nodiscard]] int below(int n) noexcept { return int(g_() % std::uint64_t(n)); }
    /// +1 or −1 with equal probability.
    [[nodiscard]] double sign() noexcept { return (g_() & 1u) != 0 ? 1.0 : -1.0; }
    /// A point uniform in the cube [−h, h]³.
    [[nodiscard]] lanecast::Vec3 in_cube(double h) noexcept;
    /// A direction uniform on the unit sphere (normalized Gaussian triple).
    [[nodiscard]] lanecast::Vec3 direction() noexcept;
    /// A unit vector uniform on the circle perpendicular to the unit vector `w`.
    [[nodiscard]] lanecast::Vec3 direction_perpendicular(const lanecast::Vec3& w) noexcept;
    /// A unit vector within `max_angle` radians of the unit vector `w` (uniform in angle).
    [[nodiscard]] lanecast::Vec3 direction_near(const lanecast::Vec3& w, double max_angle) noexcept;
    /// A fresh 64-bit seed for a sub-case.
    [[nodiscard]] std::uint64_t next_seed() noexcept { return g_(); }

private:
    std::mt19937_64 g_;
};

}  // namespace numerics
