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
#include "bvh/bvh_packet_rays.hpp"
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

// bvh_packet's steps follow, each always inlined (as are packet_rays and narrow): they are its
// body in named parts, and the walk compiles as the one function it was. Left to the inliner,
// packet_rays and child_rays were calls on some ISAs (SSE4.2, AVX-512): one per node visited.

/// An entry of the walk: a node (count 0) or a leaf's spheres [first, first + count), the least
/// entry distance of its rays, which rays entered it, and its level.
struct PacketEntry {
    std::uint32_t first, count;
    float t;
    unsigned rays, depth;
};

/// The rays of `rays` that still enter an entry at distance `t`: live, and t not beyond their
/// nearest hit.
template <int N>
[[gnu::always_inline]]
inline unsigned entering(const PacketRays<N>& p, unsigned rays, float t) noexcept {
    unsigned out = 0;
    for (const int l : set_bits(rays & p.live)) {
        if (t <= p.best_box[l]) out |= 1u << l;
    }
    return out;
}

/// The spheres [first, first + count) of a leaf against the rays of `r` (G::step at a time),
/// committed into `g`; ties need the break, leaves coming out of id order. Returns true when an
/// occlusion query may stop.
template <unsigned F, Walk K, class T, class Arch>
[[gnu::always_inline]]
inline bool leaf_hits(const SphereView<T>& sp, std::uint32_t first, std::uint32_t count, const RayLanes<T, Arch>& r,
                      Gather<T, Arch, K.any_hit>& g) noexcept {
    using G = Fetch<T, Arch, K.paired>;
    for (std::uint32_t i = first; i < first + count; i += std::uint32_t(G::step)) {
        Mask<T, Arch> ok;
        const Batch3<T, Arch> centre{G::at(sp.cx, i), G::at(sp.cy, i), G::at(sp.cz, i)};
        const auto t = sphere_solve<F, K>(r, centre, G::at(sp.r2, i), ok);
        if (xsimd::none(ok)) continue;
        if (g.template add<true>(ok, t, G::at(sp.id, i), r.valid)) return true;
    }
    return false;
}

/// Per child of a node: the rays that may enter it and the least of their entry distances
/// (+inf where none does).
struct ChildRays {
    alignas(64) float t[kBvhWidth];
    unsigned rays[kBvhWidth];
};

/// Which of `rays` may enter each child of `nd`. Rays that share a hull are tested as one in the
/// top kHullLevels levels (`by_hull`): all of them enter the children the hull's box test keeps.
/// Otherwise, and below those levels, ray by ray (node_hits).
template <class Arch, int N>
[[gnu::always_inline]]
inline void child_rays(const BvhNode& nd, const PacketRays<N>& p, unsigned rays, bool by_hull,
                       ChildRays& ch) noexcept {
    for (float& v : ch.t) v = INFINITY;
    for (unsigned& m : ch.rays) m = 0;
    if (by_hull) {
        for (const int c : set_bits(node_hits_hull<Arch>(nd, p.box, p.hull_tmin, p.hull_best, ch.t))) ch.rays[c] = rays;
        return;
    }
    for (const int l : set_bits(rays)) {
        alignas(64) float tn[kBvhWidth];
        unsigned bits = 0xFFu;
        if (p.br[l].all)
            for (float& v : tn) v = -INFINITY;
        else
            bits = node_hits<Arch>(nd, p.br[l], p.tmin_box[l], p.best_box[l], tn);
        for (const int c : set_bits(bits)) {
            ch.rays[c] |= 1u << l;
            ch.t[c] = tn[c] < ch.t[c] ? tn[c] : ch.t[c];
        }
    }
}

/// Pushes the children of `nd` that some ray enters (empty slots never), nearest on top.
[[gnu::always_inline]]
inline void push_children(BvhStack<PacketEntry>& stack, const BvhNode& nd, const ChildRays& ch,
                          unsigned depth) noexcept {
    const int base = stack.mark();
    for (int c = 0; c < kBvhWidth; ++c) {
        if (ch.rays[c] == 0 || (nd.count[c] == 0 && nd.box[0][c] == INFINITY)) continue;
        stack.push_by_distance(base, {nd.first[c], nd.count[c], ch.t[c], ch.rays[c], depth});
    }
}

/// The spheres of the BVH against the rays of `r` (kRays rays; lanes 2l, 2l + 1 for ray l when
/// `K.paired`), committed into `g`. Returns true when an occlusion query may stop (every valid
/// lane occluded).
template <unsigned F, Walk K, class T, class Arch>
bool bvh_packet(const SphereView<T>& sp, const Bvh& bvh, const RayLanes<T, Arch>& r,
                Gather<T, Arch, K.any_hit>& g) noexcept {
    PacketRays<kRays<T, Arch, K>> p = packet_rays<F, K>(bvh, r);
    BvhStack<PacketEntry> stack;
    if (p.live != 0) stack.push({0, 0, -INFINITY, p.live, 0});
    while (!stack.empty()) {
        const PacketEntry e = stack.pop();
        const unsigned rays = entering(p, e.rays, e.t);
        if (rays == 0) continue;
        if (e.count > 0) {
            if (leaf_hits<F, K>(sp, e.first, e.count, r, g)) return true;
            narrow<K>(p, g);
            continue;
        }
        const BvhNode& nd = bvh.nodes[e.first];
        ChildRays ch;
        child_rays<Arch>(nd, p, rays, p.hull && e.depth < kHullLevels, ch);
        push_children(stack, nd, ch, e.depth + 1);
    }
    return false;
}

}  // namespace
}  // namespace lanecast::detail
