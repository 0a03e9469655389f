#pragma once
// Packet traversal of the 8-wide BVH (docs/design.md §12) for coherent rays: the rays of one
// vector walk the tree together. Each node's 8 child boxes are tested against each ray still
// in the entry (node_hits, the single-ray test with its pads, so no box is culled that the
// single-ray traversal keeps); a child is visited once for every ray that entered it, nearest
// first by the least entry distance. A leaf is solved for all rays at once with the brute-force
// loop's vector layout (sphere broadcast, or two spheres per instruction when paired), so each
// lane's t is the same bit for bit; ties go to the lower id because leaves come out of id order.
// What this saves over one traversal per ray: the pops, sorts and branches are paid once per
// packet, and a leaf costs count/step solves instead of one per ray.
#include "bvh/bvh_packet_box.hpp"
#include "bvh/bvh_stack.hpp"
#include "common/set_bits.hpp"

#include <lanecast/packet.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Direction component a of ray l of a general or coherent packet.
template <class T>
inline T dir(const RayPacket<T>& p, int l, int a) noexcept { return a == 0 ? p.dx[l] : a == 1 ? p.dy[l] : p.dz[l]; }
template <class T>
inline T dir(const CoherentPacket<T>& p, int, int a) noexcept { return a == 0 ? p.dx : a == 1 ? p.dy : p.dz; }

/// Whether the active rays of a packet are coherent enough to walk a BVH of extent `extent`
/// (Bvh::extent) together: one direction octant (−0 counts as negative), origins within
/// extent/64 of each other and directions, each scaled to a largest component of 1, within
/// 1/8 of each other per component. Lanes that are not rays (non-finite, zero direction) miss
/// either way and are ignored. Measured on the `scale/` and `occluded/` rows: pinhole packets
/// (one origin, adjacent pixels) gain, while shadow rays from scattered hit points share an
/// octant but not their origins, and walking together made them slower than brute force
/// (their hull spans the scene).
template <class T, class Packet>
inline bool coherent(const Packet& p, LaneMask mask, double extent) noexcept {
    double o_lo[3], o_hi[3], d_lo[3], d_hi[3];
    for (int a = 0; a < 3; ++a) o_lo[a] = d_lo[a] = INFINITY, o_hi[a] = d_hi[a] = -INFINITY;
    int octant = -1;
    for (int l = 0; l < kPacketSize; ++l) {
        if (((mask >> l) & 1u) == 0) continue;
        const double o[3] = {double(p.ox[l]), double(p.oy[l]), double(p.oz[l])};
        const double d[3] = {double(dir(p, l, 0)), double(dir(p, l, 1)), double(dir(p, l, 2))};
        const double m = std::max(std::fabs(d[0]), std::max(std::fabs(d[1]), std::fabs(d[2])));
        if (!(m > 0 && m <= 1e308) || !(std::fabs(o[0]) + std::fabs(o[1]) + std::fabs(o[2]) <= 1e308)) continue;
        const int oct = (std::signbit(d[0]) ? 1 : 0) | (std::signbit(d[1]) ? 2 : 0) | (std::signbit(d[2]) ? 4 : 0);
        if (octant >= 0 && oct != octant) return false;
        octant = oct;
        for (int a = 0; a < 3; ++a) {
            o_lo[a] = std::min(o_lo[a], o[a]), o_hi[a] = std::max(o_hi[a], o[a]);
            d_lo[a] = std::min(d_lo[a], d[a] / m), d_hi[a] = std::max(d_hi[a], d[a] / m);
        }
    }
    for (int a = 0; a < 3; ++a)
        if (o_hi[a] - o_lo[a] > extent / 64 || d_hi[a] - d_lo[a] > 0.125) return false;
    return true;
}

/// Node levels (from the root) tested against the packet's hull; deeper nodes are tested ray
/// by ray. Near the root the boxes are wide and the hull is as tight as the rays; deep in a
/// 10^6-sphere tree the boxes are smaller than the hull (8 adjacent pinhole pixels fan out
/// wider than a sphere) and the hull visits leaves no ray enters. Measured on the
/// `scale/<n>/pinhole/packet` rows, ratio to Embree at 10^4 / 10^5 / 10^6: hull everywhere
/// 1.06 / 1.51 / 1.56, never 1.22 / 1.29 / 1.18, two levels 1.15 / 1.36 / 1.19 (one loaded run).
inline constexpr unsigned kHullLevels = 2;

/// The spheres of the BVH against the rays of `r` (kStep rays; lanes 2l, 2l + 1 for ray l when
/// `K.paired`), committed into `g`. Returns true when an occlusion query may stop (every valid
/// lane occluded).
template <unsigned F, Walk K, class T, class Arch>
bool bvh_packet(const SphereView<T>& sp, const Bvh& bvh, const RayLanes<T, Arch>& r,
                Gather<T, Arch, K.any_hit>& g) noexcept {
    using S = Simd<T, Arch>;
    using G = Fetch<T, Arch, K.paired>;
    constexpr int W = S::W;
    constexpr int N = K.paired ? W / 2 : W;      // rays in the vector
    constexpr int lane = K.paired ? 2 : 1;       // lane of ray l: lane·l
    alignas(64) T ox[W], oy[W], oz[W], dx[W], dy[W], dz[W], lo[W], hi[W];
    r.o.x.store_aligned(ox), r.o.y.store_aligned(oy), r.o.z.store_aligned(oz);
    r.d.x.store_aligned(dx), r.d.y.store_aligned(dy), r.d.z.store_aligned(dz);
    r.eps.store_aligned(lo), r.tmax.store_aligned(hi);
    const unsigned valid = S::bits(r.valid);
    BoxRay br[N];
    float tmin_box[N], best_box[N];
    unsigned live = 0;
    for (int l = 0; l < N; ++l) {
        const int k = lane * l;
        if (((valid >> k) & 1u) == 0) continue;
        const T o[3] = {ox[k], oy[k], oz[k]}, d[3] = {dx[k], dy[k], dz[k]};
        br[l] = query_box_ray<T, F>(bvh, o, d);
        tmin_box[l] = float_below(double(lo[k]) * br[l].to_box);
        best_box[l] = float_above(double(hi[k]) * br[l].to_box);
        live |= 1u << l;
    }
    // Rays that share a hull are tested as one in the top kHullLevels levels (bvh_packet_box.hpp);
    // the others, and every ray below those levels, ray by ray.
    const bool hull = live != 0 && hull_fits(br, live);
    const PacketBox box = hull ? PacketBox::of(br, live) : PacketBox{};
    float hull_tmin = INFINITY, hull_best = -INFINITY;
    for (const int l : set_bits(live)) {
        hull_tmin = std::min(hull_tmin, tmin_box[l]), hull_best = std::max(hull_best, best_box[l]);
    }
    struct Entry { std::uint32_t first, count; float t; unsigned rays, depth; };
    BvhStack<Entry> stack;
    if (live != 0) stack.push({0, 0, -INFINITY, live, 0});
    while (!stack.empty()) {
        const Entry e = stack.pop();
        unsigned rays = 0;
        for (const int l : set_bits(e.rays & live)) {
            if (e.t <= best_box[l]) rays |= 1u << l;
        }
        if (rays == 0) continue;
        if (e.count > 0) {
            for (std::uint32_t i = e.first; i < e.first + e.count; i += std::uint32_t(G::step)) {
                typename S::M ok;
                const Batch3<T, Arch> centre{G::at(sp.cx, i), G::at(sp.cy, i), G::at(sp.cz, i)};
                const auto t = sphere_solve<F, K>(r, centre, G::at(sp.r2, i), ok);
                if (xsimd::none(ok)) continue;
                if (g.template add<true>(ok, t, G::at(sp.id, i), r.valid)) return true;
            }
            if constexpr (K.any_hit) {
                const unsigned hit = S::bits(g.hit);
                for (int l = 0; l < N; ++l)
                    if (((hit >> (lane * l)) & (K.paired ? 3u : 1u)) != 0) live &= ~(1u << l);
            } else {
                alignas(64) T ts[W];
                g.t.store_aligned(ts);
                hull_best = -INFINITY;
                for (const int l : set_bits(live)) {
                    const T t = K.paired && ts[2 * l + 1] < ts[2 * l] ? ts[2 * l + 1] : ts[lane * l];
                    best_box[l] = float_above(double(t) * br[l].to_box);
                    hull_best = std::max(hull_best, best_box[l]);
                }
            }
            continue;
        }
        const BvhNode& nd = bvh.nodes[e.first];
        alignas(64) float child_t[kBvhWidth];
        unsigned child_rays[kBvhWidth] = {};
        for (float& v : child_t) v = INFINITY;
        if (hull && e.depth < kHullLevels) {
            for (const int c : set_bits(node_hits_hull<Arch>(nd, box, hull_tmin, hull_best, child_t))) child_rays[c] = rays;
            rays = 0;
        }
        for (const int l : set_bits(rays)) {
            alignas(64) float tn[kBvhWidth];
            unsigned bits = 0xFFu;
            if (br[l].all)
                for (float& v : tn) v = -INFINITY;
            else
                bits = node_hits<Arch>(nd, br[l], tmin_box[l], best_box[l], tn);
            for (const int c : set_bits(bits)) {
                child_rays[c] |= 1u << l;
                child_t[c] = tn[c] < child_t[c] ? tn[c] : child_t[c];
            }
        }
        const int base = stack.mark();
        for (int c = 0; c < kBvhWidth; ++c) {
            if (child_rays[c] == 0 || (nd.count[c] == 0 && nd.box[0][c] == INFINITY)) continue;
            stack.push_by_distance(base, {nd.first[c], nd.count[c], child_t[c], child_rays[c], e.depth + 1});
        }
    }
    return false;
}

}  // namespace
}  // namespace lanecast::detail
