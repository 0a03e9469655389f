// Scene side of the BVH build: one outward-rounded float box per sphere, then the tree.
#include "bvh/bvh_scene.hpp"
#include "bvh/float_pad.hpp"
#include "common/rounding.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <cmath>

namespace lanecast::detail {

namespace {
double least(double a, double b) noexcept { return b < a ? b : a; }
/// The middle of [lo, hi], finite whatever the bounds: a double scene's sphere beyond float's
/// range has an infinite float box (±inf, or −inf..+inf), whose float midpoint would be inf or
/// NaN and make the build's binning undefined. Centroids only steer the splits.
float centre(float lo, float hi) noexcept {
    const double m = 0.5 * double(lo) + 0.5 * double(hi);
    constexpr double big = std::numeric_limits<float>::max();
    return std::isnan(m) ? 0.0f : float(std::clamp(m, -big, big));
}
double most(double a, double b) noexcept { return b > a ? b : a; }
}  // namespace

std::vector<std::uint32_t> build_scene_bvh(const std::vector<SphereDesc>& spheres, int leaf_max, Bvh& out) {
    const std::size_t n = spheres.size();
    std::vector<BvhPrim> prims(n);
    out.extent = 0, out.min_radius = INFINITY;
    for (std::size_t k = 0; k < n; ++k) {
        const SphereDesc& s = spheres[k];
        const double c[3] = {s.center.x, s.center.y, s.center.z};
        // The float sphere's values, exactly, in double: float queries test those.
        const double rf = double(float(s.radius)), r = most(s.radius, rf);
        double reach = r;
        BvhPrim& p = prims[k];
        for (int a = 0; a < 3; ++a) {
            const double cf = double(float(c[a]));
            p.lo[a] = float_below(least(c[a] - s.radius, cf - rf));
            p.hi[a] = float_above(most(c[a] + s.radius, cf + rf));
            p.c[a] = centre(p.lo[a], p.hi[a]);
            reach += most(std::fabs(c[a]), std::fabs(cf));
        }
        p.index = std::uint32_t(k);
        out.extent = most(out.extent, reach);
        out.min_radius = least(out.min_radius, least(s.radius, rf));
    }
    set_float_pad_terms(out);
    // c ± r rounds to double before `below`/`above`; the per-ray pad's 8·u_float·M term
    // (bvh_traverse.hpp) is far larger than that.
    build_bvh(prims, std::min(leaf_max, 16), out);
    std::vector<std::uint32_t> order(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = prims[k].index;
    return order;
}

}  // namespace lanecast::detail
