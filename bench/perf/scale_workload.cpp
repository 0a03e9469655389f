#include "scale_workload.hpp"

#include <cmath>
#include <random>

namespace lanecast::bench {

namespace {
double unit(std::mt19937_64& g) { return double(g() >> 11) * 0x1p-53; }
Vec3 in_cube(std::mt19937_64& g) { return {2 * unit(g) - 1, 2 * unit(g) - 1, 2 * unit(g) - 1}; }
Vec3 direction(std::mt19937_64& g) {
    for (;;) {
        const Vec3 v = in_cube(g);
        const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
        if (n > 1e-3 && n <= 1) return {v.x / n, v.y / n, v.z / n};
    }
}
}  // namespace

std::vector<SphereDesc> scale_spheres(std::size_t n) {
    std::mt19937_64 g(n);
    const double r = 0.5 * std::pow(double(n), -1.0 / 3.0);
    std::vector<SphereDesc> out(n);
    for (auto& s : out) s = {in_cube(g), r * (0.5 + unit(g)), {float(unit(g)), float(unit(g)), float(unit(g))}};
    return out;
}

SceneBuilder scale_builder(const std::vector<SphereDesc>& spheres, Accel accel) {
    SceneBuilder b;
    b.reserve(spheres.size()).accel(accel);
    for (const auto& s : spheres) b.add(s);
    return b;
}

std::vector<RayPacket<float>> pinhole_packets() {
    constexpr int res = 128;
    const double ex = 0, ey = 0.3, ez = 3.2, d = 1.6;  // view-plane distance in units of the half-width
    // w = (e − l)/|e − l|, u = up × w, v = w × u (docs/design.md §13), up = +y.
    const double el = std::sqrt(ey * ey + ez * ez);
    const double w[3] = {0, ey / el, ez / el}, u[3] = {1, 0, 0};
    const double v[3] = {w[1] * u[2] - w[2] * u[1], w[2] * u[0] - w[0] * u[2], w[0] * u[1] - w[1] * u[0]};
    std::vector<RayPacket<float>> out;
    for (int r0 = 0; r0 < res; r0 += 2)
        for (int c0 = 0; c0 < res; c0 += 4) {
            RayPacket<float> p{};
            for (int l = 0; l < 8; ++l) {
                const double x = (c0 + l % 4 - res / 2 + 0.5) / (res / 2), y = (r0 + l / 4 - res / 2 + 0.5) / (res / 2);
                double dir[3];
                for (int a = 0; a < 3; ++a) dir[a] = x * u[a] + y * v[a] - d * w[a];
                const double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
                p.ox[l] = float(ex), p.oy[l] = float(ey), p.oz[l] = float(ez);
                p.dx[l] = float(dir[0] / n), p.dy[l] = float(dir[1] / n), p.dz[l] = float(dir[2] / n);
            }
            out.push_back(p);
        }
    return out;
}

std::vector<Ray<float>> incoherent_rays(std::size_t n_spheres) {
    std::mt19937_64 g(n_spheres * 7 + 1);
    std::vector<Ray<float>> out(16384);
    for (auto& r : out) {
        const Vec3 o = in_cube(g), d = direction(g);
        r = {float(o.x), float(o.y), float(o.z), float(d.x), float(d.y), float(d.z)};
    }
    return out;
}

std::vector<Ray<float>> shadow_rays(std::size_t n_spheres) {
    std::mt19937_64 g(n_spheres * 7 + 2);
    std::vector<Ray<float>> out(16384);
    for (auto& r : out) {
        const Vec3 o = in_cube(g);
        r = {float(o.x), float(o.y), float(o.z), float(3 - o.x), float(3 - o.y), float(3 - o.z)};
    }
    return out;
}

std::vector<RayPacket<double>> widen(const std::vector<RayPacket<float>>& p) {
    std::vector<RayPacket<double>> out(p.size());
    for (std::size_t k = 0; k < p.size(); ++k)
        for (int l = 0; l < 8; ++l) {
            out[k].ox[l] = p[k].ox[l], out[k].oy[l] = p[k].oy[l], out[k].oz[l] = p[k].oz[l];
            out[k].dx[l] = p[k].dx[l], out[k].dy[l] = p[k].dy[l], out[k].dz[l] = p[k].dz[l];
        }
    return out;
}

std::vector<Ray<double>> widen(const std::vector<Ray<float>>& r) {
    std::vector<Ray<double>> out(r.size());
    for (std::size_t i = 0; i < r.size(); ++i) out[i] = {r[i].ox, r[i].oy, r[i].oz, r[i].dx, r[i].dy, r[i].dz};
    return out;
}

}  // namespace lanecast::bench
