// Scene side of the BVH build: one outward-rounded float box per sphere, then the tree.
#include "bvh_scene.hpp"

#include <algorithm>
#include <cmath>

namespace lanecast::detail {

namespace {
float below(double x) noexcept {
    float f = float(x);
    if (double(f) > x) f = std::nextafter(f, -INFINITY);
    return f;
}
float above(double x) noexcept {
    float f = float(x);
    if (double(f) < x) f = std::nextafter(f, INFINITY);
    return f;
}
}  // namespace

std::vector<std::uint32_t> build_scene_bvh(const Scene::Impl& scene,
                                           const std::vector<std::uint32_t>& sphere_ids, int leaf_max, Bvh& out) {
    const std::size_t n = sphere_ids.size();
    std::vector<float> box(6 * n);
    out.extent = 0, out.min_radius = INFINITY;
    for (std::size_t k = 0; k < n; ++k) {
        const SphereDesc& s = scene.sphere(sphere_ids[k]);
        const double c[3] = {s.center.x, s.center.y, s.center.z};
        // The float sphere's values, exactly, in double: float queries test those.
        const double rf = double(float(s.radius)), r = std::fmax(s.radius, rf);
        double reach = r;
        for (int a = 0; a < 3; ++a) {
            const double cf = double(float(c[a]));
            box[a * n + k] = below(std::fmin(c[a] - s.radius, cf - rf));
            box[(a + 3) * n + k] = above(std::fmax(c[a] + s.radius, cf + rf));
            reach += std::fmax(std::fabs(c[a]), std::fabs(cf));
        }
        out.extent = std::fmax(out.extent, reach);
        out.min_radius = std::fmin(out.min_radius, std::fmin(s.radius, rf));
    }
    // c ± r rounds to double before `below`/`above`; the per-ray pad's 8·u_float·M term
    // (bvh_traverse.hpp) is far larger than that.
    const BvhInput in{box.data(), box.data() + n, box.data() + 2 * n, box.data() + 3 * n, box.data() + 4 * n,
                      box.data() + 5 * n, n};
    std::vector<std::uint32_t> order;
    build_bvh(in, std::min(leaf_max, 16), out, order);
    std::vector<std::uint32_t> ids(n);
    for (std::size_t k = 0; k < n; ++k) ids[k] = sphere_ids[order[k]];
    return ids;
}

}  // namespace lanecast::detail
