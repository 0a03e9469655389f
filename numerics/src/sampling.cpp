#include <numerics/sampling.hpp>

#include <cmath>

namespace numerics {

using lanecast::Vec3;

Vec3 add(const Vec3& a, const Vec3& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 sub(const Vec3& a, const Vec3& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 scale(double s, const Vec3& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
double dot(const Vec3& a, const Vec3& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(const Vec3& a, const Vec3& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double norm(const Vec3& a) noexcept { return std::sqrt(dot(a, a)); }
Vec3 unit(const Vec3& a) noexcept { return scale(1 / norm(a), a); }

Vec3 perpendicular(const Vec3& w) noexcept {
    // Cross with the axis least aligned with w: never near-parallel, so the result is accurate.
    const double ax = std::fabs(w.x), ay = std::fabs(w.y), az = std::fabs(w.z);
    const Vec3 axis = ax <= ay && ax <= az ? Vec3{1, 0, 0} : ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
    return unit(cross(w, axis));
}

double Rng::log_uniform(double lo, double hi) noexcept {
    return std::pow(10.0, uniform(std::log10(lo), std::log10(hi)));
}

Vec3 Rng::in_cube(double h) noexcept {
    const double x = uniform(-h, h), y = uniform(-h, h);
    return {x, y, uniform(-h, h)};
}

Vec3 Rng::direction() noexcept {
    for (;;) {
        // Box–Muller pairs; written out so the sequence is the same on every library.
        const double u1 = uniform(), u2 = uniform(), u3 = uniform(), u4 = uniform();
        if (u1 <= 0 || u3 <= 0) continue;
        const double r1 = std::sqrt(-2 * std::log(u1)), r2 = std::sqrt(-2 * std::log(u3));
        const Vec3 g{r1 * std::cos(2 * M_PI * u2), r1 * std::sin(2 * M_PI * u2), r2 * std::cos(2 * M_PI * u4)};
        if (norm(g) > 1e-6) return unit(g);
    }
}

Vec3 Rng::direction_perpendicular(const Vec3& w) noexcept {
    const Vec3 e1 = perpendicular(w), e2 = cross(w, e1);
    const double phi = uniform(0, 2 * M_PI);
    return unit(add(scale(std::cos(phi), e1), scale(std::sin(phi), e2)));
}

Vec3 Rng::direction_near(const Vec3& w, double max_angle) noexcept {
    const double theta = uniform(0, max_angle);
    const Vec3 e = direction_perpendicular(w);
    return unit(add(scale(std::cos(theta), w), scale(std::sin(theta), e)));
}

}  // namespace numerics
