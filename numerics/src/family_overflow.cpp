// Overflow: origins 5e18..1e24 from a sphere of radius 1e16..1e18, so that |f|² = |o − c|²
// overflows float beyond |f| ≈ 1.8e19 (the scene itself stays valid for float). A float
// query must then miss or return the entry root, never the exit root (docs/design.md §6).
#include "generators.hpp"

namespace numerics::gen {
namespace {

constexpr int kCases = 24;
constexpr int kRays = 32;
constexpr double kReach = 1.3;

}  // namespace

Family overflow(Mode mode, std::uint64_t seed) {
    return draw("overflow", mode, seed, kCases, [&](int, Rng& rng) {
        const double r = rng.log_uniform(1e16, 1e18), dist = rng.log_uniform(5e18, 1e24);
        Case c;
        if (mode == Mode::ortho) {
            c = ortho_case(16, 16, 2 * kReach * r / 16, dist);
            add_sphere(c, {0, 0, 0}, r);
        } else {
            const lanecast::Vec3 centre = rng.in_cube(1e3);
            add_sphere(c, centre, r);
            disk_rays(c, mode, rng, centre, r, rng.direction(), dist, kRays, kReach);
        }
        c.note = "|f| up to 1e24";
        return c;
    });
}

}  // namespace numerics::gen
