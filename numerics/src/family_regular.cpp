// Random regular scenes, and the two families that reuse them: unnormalized directions and
// non-finite inputs mixed among valid rays.
#include "generators.hpp"

#include <limits>

namespace numerics::gen {
namespace {

using lanecast::Vec3;

constexpr int kCases = 4;
constexpr int kRays = 256;

// 12 spheres (r in [0.5, 3]) and 2 planes through the cube [−10, 10]³, in random order.
void random_objects(Case& c, Rng& rng) {
    for (int i = 0; i < 14; ++i) {
        if (i == 3 || i == 9)
            add_plane(c, rng.in_cube(10), rng.direction());
        else
            add_sphere(c, rng.in_cube(10), rng.uniform(0.5, 3));
    }
}

// kRays rays aimed at points of the cube from 15..40 away; |d| drawn by `length`.
template <class Length>
void random_rays(Case& c, Mode mode, Rng& rng, Length&& length) {
    Directions dirs(mode);
    double len = 1;
    for (std::size_t i = 0; i < kRays; ++i) {
        const Vec3 d = dirs.next(i, [&] {
            len = length();
            return rng.direction();
        });
        c.rays.push_back(aimed(rng.in_cube(10), d, rng.uniform(15, 40), len));
    }
}

Family random_family(const char* name, Mode mode, std::uint64_t seed, bool unit_length) {
    return draw(name, mode, seed, kCases, [&](int, Rng& rng) {
        Case c = mode == Mode::ortho ? ortho_case(32, 32, 0.75, 100) : Case{};
        random_objects(c, rng);
        if (mode != Mode::ortho)
            random_rays(c, mode, rng, [&] { return unit_length ? 1.0 : rng.log_uniform(1e-3, 1e3); });
        c.note = unit_length ? "14 objects" : "14 objects, |d| in 1e-3..1e3";
        return c;
    });
}

// Replaces ray components by NaN, ±inf or zero. Kinds 0–2 touch only the origin (what a
// coherent packet can carry per lane); 3–5 the direction.
void break_ray(lanecast::Ray<double>& r, int kind, Rng& rng) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    double* o[3] = {&r.ox, &r.oy, &r.oz};
    double* d[3] = {&r.dx, &r.dy, &r.dz};
    const int axis = rng.below(3);
    switch (kind) {
        case 0: *o[axis] = nan; break;
        case 1: *o[axis] = rng.sign() * inf; break;
        case 2: r.ox = r.oy = r.oz = nan; break;
        case 3: *d[axis] = nan; break;
        case 4: *d[axis] = rng.sign() * inf; break;
        default: r.dx = r.dy = r.dz = 0; break;
    }
}

}  // namespace

Family regular(Mode mode, std::uint64_t seed) { return random_family("regular", mode, seed, true); }

Family unnormalized(Mode mode, std::uint64_t seed) { return random_family("unnormalized", mode, seed, false); }

Family nonfinite(Mode mode, std::uint64_t seed) {
    Family f = random_family("nonfinite", mode, seed, true);
    Rng rng(seed ^ 0x9e3779b97f4a7c15ull);
    for (Case& c : f.cases) {
        c.note = "half the lanes NaN/inf/zero";
        for (std::size_t i = 0; i < c.rays.size(); ++i) {
            if (rng.below(2) == 0) continue;
            break_ray(c.rays[i], mode == Mode::coherent ? rng.below(3) : rng.below(6), rng);
        }
        if (mode == Mode::coherent && c.rays.size() >= 16) {
            // One packet whose shared direction is NaN, one whose shared direction is zero.
            for (std::size_t i = 0; i < 8; ++i) c.rays[i].dy = std::numeric_limits<double>::quiet_NaN();
            for (std::size_t i = 8; i < 16; ++i) c.rays[i].dx = c.rays[i].dy = c.rays[i].dz = 0;
        }
    }
    return f;
}

}  // namespace numerics::gen
