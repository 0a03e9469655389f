// Far small spheres: a sphere of radius r at distance D = 1e2..1e7 r, seen from a random
// orientation (axis-aligned rays make f·d exact and flatter every formula). The textbook
// discriminant b² − 4ac cancels catastrophically once (D/r)² approaches 1/u.
#include "generators.hpp"

#include <cmath>
#include <cstdio>

namespace numerics::gen {
namespace {

using lanecast::Vec3;

constexpr int kCases = 48;
constexpr int kRays = 64;
constexpr double kReach = 1.3;  // rays aim up to 1.3 r off the centre: hits and misses

// D/r for case k: stratified over the decades 1e2..1e7.
double ratio(int k, Rng& rng) { return std::pow(10.0, 2 + 5 * (k + rng.uniform()) / kCases); }

std::string note(double ratio) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "D/r=%.1e", ratio);
    return buf;
}

}  // namespace

Family far_small(Mode mode, std::uint64_t seed) {
    return draw("far-small", mode, seed, kCases, [&](int k, Rng& rng) {
        const double q = ratio(k, rng), r = rng.log_uniform(0.1, 10), dist = q * r;
        Case c;
        if (mode == Mode::ortho) {
            const double px = 2 * kReach * r / 16;
            c = ortho_case(16, 16, px, 100);
            add_sphere(c, {rng.uniform(-0.5, 0.5) * px, rng.uniform(-0.5, 0.5) * px, 100 - dist}, r);
        } else {
            const Vec3 w = rng.direction(), centre = add(rng.in_cube(1), scale(dist, w));
            add_sphere(c, centre, r);
            disk_rays(c, mode, rng, centre, r, w, dist, kRays, kReach);
        }
        c.note = note(q);
        return c;
    });
}

}  // namespace numerics::gen
