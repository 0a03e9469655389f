// Huge spheres near the camera: R = 1e6 with the camera 1 above the surface. f = o − c is
// ~R long while the root is ~1, so any formula that starts from the rounded f has a near-root
// error of ~u·R/h (docs/design.md §6): float cannot do better, double can.
#include "generators.hpp"

#include <cmath>

namespace numerics::gen {
namespace {

using lanecast::Vec3;

constexpr int kCases = 16;
constexpr int kRays = 64;
constexpr double kCone = 1.0;  // rays within 1 rad (57°) of straight down: all hit

}  // namespace

Family huge_near(Mode mode, std::uint64_t seed) {
    return draw("huge-near", mode, seed, kCases, [&](int, Rng& rng) {
        Case c;
        if (mode == Mode::ortho) {
            // zw not a round number, so that zw − cz is rounded as in a real scene.
            const double zw = rng.uniform(-100, 100);
            c = ortho_case(16, 16, 1.0 / 16, zw);
            add_sphere(c, {rng.uniform(-1, 1), rng.uniform(-1, 1), zw - kHugeHeight - kHugeRadius}, kHugeRadius);
        } else {
            const Vec3 up = rng.direction(), cam = rng.in_cube(10);
            add_sphere(c, sub(cam, scale(kHugeRadius + kHugeHeight, up)), kHugeRadius);
            Directions dirs(mode);
            for (std::size_t i = 0; i < kRays; ++i) {
                const Vec3 d = dirs.next(i, [&] { return rng.direction_near(scale(-1, up), kCone); });
                // Coherent packets start from a 2 × 2 patch of the camera's tangent plane.
                const Vec3 lateral = mode == Mode::general ? Vec3{} : scale(rng.uniform(0, 1), rng.direction_perpendicular(up));
                const Vec3 o = add(cam, lateral);
                c.rays.push_back({o.x, o.y, o.z, d.x, d.y, d.z});
            }
        }
        c.note = "R=1e6 h=1";
        return c;
    });
}

}  // namespace numerics::gen
