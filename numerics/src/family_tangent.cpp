// Tangent and near-tangent rays: the ray's line passes at r(1 + η) from the centre, η = 0 or
// |η| = 1e-9..1e-1 either side. Inside the ambiguity band |l* − r| ≤ 8u(|f| + r) either answer
// is right; outside it the classification must be exact.
#include "generators.hpp"

namespace numerics::gen {
namespace {

using lanecast::Vec3;

constexpr int kCases = 32;
constexpr int kRays = 64;

// η: exactly 0 one time in 8, else ±1e-9..1e-1.
double draw_eta(Rng& rng) { return rng.below(8) == 0 ? 0.0 : rng.sign() * rng.log_uniform(1e-9, 1e-1); }

// Orthographic: pixel origins are integer multiples of s (odd hres), so a sphere of radius
// R·s, R in {5, 13, 25}, centred on the axis is exactly tangent to the pixels (3,4), (5,12),
// (7,24), (15,20) … of the Pythagorean triples; η perturbs the radius or shifts the centre.
Case ortho_tangent(int k, Rng& rng) {
    static constexpr int kRadii[3] = {5, 13, 25};
    static constexpr double kPixel[3] = {1.0 / 16, 1.0, 1024.0};
    const int rpx = kRadii[k % 3];
    const double px = kPixel[(k / 3) % 3];
    Case c = ortho_case(2 * rpx + 3, 2 * rpx + 3, px, 100);
    const double eta = (k / 9) == 0 ? 0.0 : rng.sign() * rng.log_uniform(1e-8, 1e-3);
    const bool shift = (k / 9) == 2;
    const double depth = rpx * px * rng.uniform(2, 20);
    add_sphere(c, {shift ? eta * px : 0.0, 0.0, 100 - depth}, rpx * px * (shift ? 1 : 1 + eta));
    return c;
}

}  // namespace

Family tangent(Mode mode, std::uint64_t seed) {
    return draw("tangent", mode, seed, mode == Mode::ortho ? 27 : kCases, [&](int k, Rng& local) {
        Case c;
        if (mode == Mode::ortho) {
            c = ortho_tangent(k, local);
        } else {
            const Vec3 centre = local.in_cube(50);
            const double r = local.log_uniform(0.1, 100);
            add_sphere(c, centre, r);
            Directions dirs(mode);
            for (std::size_t i = 0; i < kRays; ++i) {
                const Vec3 d = dirs.next(i, [&] { return local.direction(); });
                const Vec3 closest = add(centre, scale(r * (1 + draw_eta(local)), local.direction_perpendicular(d)));
                c.rays.push_back(aimed(closest, d, local.uniform(2, 20) * r));
            }
        }
        c.note = "near-tangent";
        return c;
    });
}

}  // namespace numerics::gen
