#pragma once
// One slab test for a whole packet: the 8 child boxes of a node against the interval hull of
// the packet's rays (Wald et al. 2006, "Ray Tracing Animated Scenes using Coherent Grid
// Traversal", and Reshetov et al. 2005 use such hulls to cull for all rays at once).
//
// Why it never culls a box that one of the rays' own tests (node_hits) keeps: per axis, every
// ray's slab distance is fl(fl(plane − o′)·inv) with o′ its padded origin. Rounding is monotone,
// so fl(plane − o′) lies in [fl(plane − max o′), fl(plane − min o′)]; with inv in [ya, yb] of
// one sign (the rays share an octant), the product is monotone in each factor on that range,
// so its extremes sit at the corners chosen below, and rounding keeps the order. Hence the
// packet's entry is at most every ray's entry and its exit at least every ray's exit; max, min
// and the 1 + 2γ₃ widening are monotone. A NaN corner (0·inf) is dropped by max/min, leaving
// that slab unbounded, as in node_hits. The box is kept when some ray might keep it: entry at
// most the packet's largest nearest t, exit beyond its smallest tmin.
#include "bvh/bvh_traverse.hpp"
#include "common/set_bits.hpp"

#include <bit>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// The packet's rays in box space as intervals per axis.
struct PacketBox {
    float o_lo_min[3], o_lo_max[3], o_hi_min[3], o_hi_max[3];  ///< padded origins, per side
    float inv_min[3], inv_max[3];
    bool negative[3];  ///< the shared sign of the direction per axis (−0 negative)

    /// The hull of `n` box rays (all finite pads, unit box scale, one octant).
    static PacketBox of(const BoxRay* rays, unsigned live) noexcept {
        PacketBox p{};
        for (int a = 0; a < 3; ++a) {
            p.o_lo_min[a] = p.o_hi_min[a] = p.inv_min[a] = INFINITY;
            p.o_lo_max[a] = p.o_hi_max[a] = p.inv_max[a] = -INFINITY;
        }
        for (const int l : set_bits(live)) {
            const BoxRay& r = rays[l];
            for (int a = 0; a < 3; ++a) {
                p.o_lo_min[a] = std::min(p.o_lo_min[a], r.o_lo[a]), p.o_lo_max[a] = std::max(p.o_lo_max[a], r.o_lo[a]);
                p.o_hi_min[a] = std::min(p.o_hi_min[a], r.o_hi[a]), p.o_hi_max[a] = std::max(p.o_hi_max[a], r.o_hi[a]);
                p.inv_min[a] = std::min(p.inv_min[a], r.inv[a]), p.inv_max[a] = std::max(p.inv_max[a], r.inv[a]);
                p.negative[a] = r.near[a] >= 3;
            }
        }
        return p;
    }
};

/// Whether the live rays can share one hull: finite pads, no box rescaling, one octant.
inline bool hull_fits(const BoxRay* rays, unsigned live) noexcept {
    const int first = std::countr_zero(live);
    for (const int l : set_bits(live)) {
        const BoxRay& r = rays[l];
        if (r.all || r.to_box != 1.0) return false;
        for (int a = 0; a < 3; ++a)
            if (r.near[a] != rays[first].near[a]) return false;
    }
    return true;
}

/// Bit c set iff child c of `nd` may hold a hit for some ray of the hull; `t_near` gets the
/// hull's entry distances (a lower bound on every ray's).
template <class Arch>
inline unsigned node_hits_hull(const BvhNode& nd, const PacketBox& p, float tmin_box, float best_box,
                               float* t_near) noexcept {
    using F = xsimd::batch<float, BoxArch<Arch>>;
    constexpr int N = int(F::size);
    const F zero(0.0f);
    unsigned bits = 0;
    for (int k = 0; k < kBvhWidth; k += N) {
        F lo = F(-INFINITY), hi = F(INFINITY);
        for (int a = 0; a < 3; ++a) {
            const F ya(p.inv_min[a]), yb(p.inv_max[a]);
            const F lower = F::load_aligned(nd.box[a] + k), upper = F::load_aligned(nd.box[a + 3] + k);
            F t_in, t_out;
            if (!p.negative[a]) {  // near plane lower (origins o_lo), far plane upper (o_hi); inv > 0
                const F x_in = lower - F(p.o_lo_max[a]), x_out = upper - F(p.o_hi_min[a]);
                t_in = xsimd::select(x_in >= zero, x_in * ya, x_in * yb);
                t_out = xsimd::select(x_out >= zero, x_out * yb, x_out * ya);
            } else {  // near plane upper (o_hi), far plane lower (o_lo); inv < 0
                const F x_in = upper - F(p.o_hi_min[a]), x_out = lower - F(p.o_lo_max[a]);
                t_in = xsimd::select(x_in >= zero, x_in * ya, x_in * yb);
                t_out = xsimd::select(x_out >= zero, x_out * yb, x_out * ya);
            }
            lo = xsimd::max(t_in, lo);  // a NaN corner is dropped (max returns its second operand)
            hi = xsimd::min(t_out, hi);
        }
        bits |= slab_verdict<Arch>(lo, hi, tmin_box, best_box, t_near, k);
    }
    return bits;
}

}  // namespace
}  // namespace lanecast::detail
