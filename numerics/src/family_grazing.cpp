// Grazing planes: rays at θ = 1e-6..1e-2 rad to the plane. The point–normal form keeps the
// numerator (a − o)·n accurate; the denominator d·n is exact for an axis-aligned normal and
// carries the rounding of a dot product (relative error ~u/θ) for an oblique one.
#include "generators.hpp"

#include <cmath>

namespace numerics::gen {
namespace {

using lanecast::Vec3;

constexpr int kCases = 32;
constexpr int kRays = 64;

Vec3 axis_normal(Rng& rng) {
    const double s = rng.sign();
    switch (rng.below(3)) {
        case 0: return {s, 0, 0};
        case 1: return {0, s, 0};
        default: return {0, 0, s};
    }
}

// Orthographic: the plane's normal makes the angle θ with the view plane, so d = (0, 0, −1)
// runs at θ to the plane; the axis-aligned kind has no y component.
Case ortho_grazing(int k, Rng& rng, bool axis) {
    Case c = ortho_case(16, 16, 1, 100);
    const double theta = std::pow(10.0, -6 + 4 * (k + rng.uniform()) / 16), psi = axis ? 0.0 : rng.uniform(0, 2 * M_PI);
    const Vec3 n{std::cos(theta) * std::cos(psi), std::cos(theta) * std::sin(psi), std::sin(theta)};
    add_plane(c, {0, 0, 100 - rng.log_uniform(0.1, 10)}, n);
    return c;
}

Family grazing(const char* name, Mode mode, std::uint64_t seed, bool axis) {
    return draw(name, mode, seed, mode == Mode::ortho ? 16 : kCases, [&](int k, Rng& local) {
        Case c;
        if (mode == Mode::ortho) {
            c = ortho_grazing(k, local, axis);
        } else {
            const Vec3 a = local.in_cube(100), n = axis ? axis_normal(local) : local.direction();
            add_plane(c, a, n);
            Directions dirs(mode);
            for (std::size_t i = 0; i < kRays; ++i) {
                const Vec3 d = dirs.next(i, [&] {
                    const double theta = local.log_uniform(1e-6, 1e-2);
                    return sub(scale(std::cos(theta), local.direction_perpendicular(n)), scale(std::sin(theta), n));
                });
                const Vec3 o = add(add(a, scale(local.log_uniform(0.1, 10), n)),
                                   scale(local.uniform(0, 100), local.direction_perpendicular(n)));
                c.rays.push_back({o.x, o.y, o.z, d.x, d.y, d.z});
            }
        }
        c.note = axis ? "axis-aligned normal" : "oblique normal";
        return c;
    });
}

}  // namespace

Family grazing_axis(Mode mode, std::uint64_t seed) { return grazing("grazing-axis", mode, seed, true); }

Family grazing_oblique(Mode mode, std::uint64_t seed) { return grazing("grazing-oblique", mode, seed, false); }

}  // namespace numerics::gen
