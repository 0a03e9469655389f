#pragma once
/// \file rng.hpp
/// A seeded generator with the few distributions the tests need, written out (not
/// std::uniform_real_distribution) so a seed gives the same scenes with every standard library.
#include <lanecast/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <random>

namespace lctest {

class Rng {
public:
    explicit Rng(std::uint64_t seed) : g_(seed) {}

    /// Uniform in [0, 1).
    double unit() { return double(g_() >> 11) * 0x1p-53; }
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
    /// Log-uniform in [lo, hi), lo > 0.
    double log_uniform(double lo, double hi) { return lo * std::exp(std::log(hi / lo) * unit()); }
    /// Uniform integer in [0, n), n > 0.
    int below(int n) { return int(g_() % std::uint64_t(n)); }
    /// True with probability p.
    bool chance(double p) { return unit() < p; }
    /// Uniform in the cube [−h, h)³.
    lanecast::Vec3 in_cube(double h) { return {uniform(-h, h), uniform(-h, h), uniform(-h, h)}; }
    /// A uniformly distributed unit vector (rejection from the cube).
    lanecast::Vec3 unit_vector() {
        for (;;) {
            const lanecast::Vec3 v = in_cube(1);
            const double n2 = v.x * v.x + v.y * v.y + v.z * v.z;
            if (n2 > 1e-4 && n2 <= 1) {
                const double n = std::sqrt(n2);
                return {v.x / n, v.y / n, v.z / n};
            }
        }
    }
    /// A raw 64-bit value (for derived seeds).
    std::uint64_t next() { return g_(); }

private:
    std::mt19937_64 g_;
};

/// a + s·b.
[[nodiscard]] inline lanecast::Vec3 axpy(const lanecast::Vec3& a, double s, const lanecast::Vec3& b) {
    return {a.x + s * b.x, a.y + s * b.y, a.z + s * b.z};
}
/// s·v.
[[nodiscard]] inline lanecast::Vec3 scaled(const lanecast::Vec3& v, double s) { return {v.x * s, v.y * s, v.z * s}; }
/// a − b.
[[nodiscard]] inline lanecast::Vec3 minus(const lanecast::Vec3& a, const lanecast::Vec3& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
[[nodiscard]] inline double dot(const lanecast::Vec3& a, const lanecast::Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
[[nodiscard]] inline lanecast::Vec3 cross(const lanecast::Vec3& a, const lanecast::Vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// v / |v| (v not zero).
[[nodiscard]] inline lanecast::Vec3 normalized(const lanecast::Vec3& v) { return scaled(v, 1 / std::sqrt(dot(v, v))); }

}  // namespace lctest
