// Ray origins on, just inside and just outside surfaces, at several distances W from the
// world origin: roots near 0 and near epsilon, where a ray leaving a surface must not hit it
// again and a ray entering must not skip to the exit root.
#include "generators.hpp"

namespace numerics::gen {
namespace {

using lanecast::Vec3;

constexpr double kDistances[4] = {1, 1e2, 1e4, 1e6};
constexpr int kCases = 24;
constexpr int kRays = 64;

// Relative offset from the surface: on (0) one time in 4, else inside or outside by 1e-7..1e-1.
double draw_offset(Rng& rng) { return rng.below(4) == 0 ? 0.0 : rng.sign() * rng.log_uniform(1e-7, 1e-1); }

// Epsilon for case k: the chapter's 1e-6, and its skeleton's 1e-3 for the last third.
double epsilon_for(int k) { return 3 * k >= 2 * kCases ? 1e-3 : 1e-6; }

// Orthographic cases: the view plane at z = W touching the top of a sphere below it (on,
// cutting it, just above it), the bottom of a sphere above it, or crossing a tilted plane.
Case ortho_surface(int k, Rng& rng) {
    const double w = kDistances[k % 4], r = rng.log_uniform(0.5, 20);
    Case c = ortho_case(17, 17, r / 32, w);
    switch ((k / 4) % 4) {
        case 0: add_sphere(c, {0, 0, w - r}, r); break;
        case 1: add_sphere(c, {0, 0, w - r * (1 - rng.log_uniform(1e-6, 1e-2))}, r); break;
        case 2: add_sphere(c, {0, 0, w + r * (1 + rng.sign() * rng.log_uniform(1e-7, 1e-3))}, r); break;
        default: add_plane(c, {0, 0, w}, {rng.uniform(-1, 1), rng.uniform(-1, 1), 1}); break;
    }
    return c;
}

}  // namespace

Family surface_origin(Mode mode, std::uint64_t seed) {
    return draw("surface-origin", mode, seed, kCases, [&](int k, Rng& local) {
        Case c;
        if (mode == Mode::ortho) {
            c = ortho_surface(k, local);
        } else {
            const double w = kDistances[k % 4];
            const bool sphere = (k / 4) % 3 != 2;
            const Vec3 at = scale(w, local.direction()), n = local.direction();
            const double r = local.log_uniform(0.5, 20);
            if (sphere) add_sphere(c, at, r); else add_plane(c, at, n);
            Directions dirs(mode);
            for (std::size_t i = 0; i < kRays; ++i) {
                const Vec3 d = dirs.next(i, [&] { return local.direction(); });
                // Sphere: a point r(1 + offset) from the centre. Plane: offset·r off the plane,
                // up to 10 r along it.
                const Vec3 o = sphere ? add(at, scale(r * (1 + draw_offset(local)), local.direction()))
                                      : add(add(at, scale(draw_offset(local) * r, n)),
                                            scale(local.uniform(0, 10) * r, local.direction_perpendicular(n)));
                c.rays.push_back({o.x, o.y, o.z, d.x, d.y, d.z});
            }
        }
        c.epsilon = epsilon_for(k);
        c.note = "origins near surfaces";
        return c;
    });
}

}  // namespace numerics::gen
