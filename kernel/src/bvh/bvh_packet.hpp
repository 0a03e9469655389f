#pragma once
// Packet traversal of the 8-wide BVH (docs/design.md §12) for coherent rays: the rays of one
// vector walk the tree together. Each node's 8 child boxes are tested against each ray still
// in the entry with the single-ray test's arithmetic and pads (node_hits; all rays in one go by
// the grouped test of bvh_packet_node.hpp), so no box is culled that the single-ray traversal
// keeps; a child is visited once for every ray that entered it, nearest first by the least
// entry distance. A leaf is solved for all rays at once with the brute-force loop's vector
// layout (sphere broadcast, or two spheres per instruction when paired), so each lane's t is
// the same bit for bit; ties go to the lower id because leaves come out of id order.
// What this saves over one traversal per ray: the pops, sorts and branches are paid once per
// packet, a node's test costs N/R vectors instead of N, and a leaf costs count/step solves
// instead of one per ray.
#include "bvh/bvh_coherence.hpp"
#include "bvh/bvh_packet_box.hpp"
#include "bvh/bvh_packet_node.hpp"
#include "bvh/bvh_packet_rays.hpp"
#include "bvh/bvh_stack.hpp"
#include "common/set_bits.hpp"

#include <lanecast/packet.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Node levels (from the root) tested against the packet's hull; deeper nodes are tested per
/// ray (grouped where they can be). Near the root the boxes are wide and the hull is as tight
/// as the rays; deep in a 10^6-sphere tree the boxes are smaller than the hull (8 adjacent
/// pinhole pixels fan out wider than a sphere) and the hull visits leaves no ray enters.
/// Measured on the `scale/<n>/pinhole/packet` rows, ratio to Embree at 10^4 / 10^5 / 10^6: hull
/// everywhere 1.06 / 1.51 / 1.56, never 1.22 / 1.29 / 1.18, two levels 1.15 / 1.36 / 1.19 (one
/// loaded run, before the grouped test); with the grouped test below them, no hull levels and
/// two were within the noise at 10^4 (a 10^6 harness run favoured two by 10 %).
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
/// nearest hit (one compare of all 8 where the box vector holds them).
template <class Arch, int N>
[[gnu::always_inline]]
inline unsigned entering(const PacketRays<N>& p, unsigned rays, float t) noexcept {
    using F = xsimd::batch<float, BoxArch<Arch>>;
    if constexpr (F::size == kBvhWidth) {
        return rays & p.live & lane_bits<BoxArch<Arch>>(F(t) <= F::load_aligned(p.best_box));
    } else {
        unsigned out = 0;
        for (const int l : set_bits(rays & p.live)) {
            if (t <= p.best_box[l]) out |= 1u << l;
        }
        return out;
    }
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

/// Which of `rays` may enter each child of `nd`; returns the children some ray enters. Rays that
/// share a hull are tested as one in the top kHullLevels levels (`by_hull`): all of them enter the
/// children the hull's box test keeps. Below those levels, all rays at once where they can be
/// grouped (`slabs`, bvh_packet_node.hpp), else ray by ray (node_hits). No box test keeps an
/// empty slot (occupied_children); a ray whose pad is not finite enters every child that is
/// not one.
template <class Arch, int N, class Slabs>
[[gnu::always_inline]]
inline unsigned child_rays(const BvhNode& nd, const PacketRays<N>& p, unsigned rays, bool by_hull, const Slabs* slabs,
                           ChildRays& ch) noexcept {
    if constexpr (!std::is_same_v<Slabs, NoSlabs>) {
        if (!by_hull && slabs != nullptr) return grouped_children(nd, *slabs, p.best_box, rays, ch.t, ch.rays);
    }
    for (float& v : ch.t) v = INFINITY;
    for (unsigned& m : ch.rays) m = 0;
    if (by_hull) {
        const unsigned kept = node_hits_hull<Arch>(nd, p.box, p.hull_tmin, p.hull_best, ch.t);
        for (const int c : set_bits(kept)) ch.rays[c] = rays;
        return kept;
    }
    unsigned kept = 0;
    for (const int l : set_bits(rays)) {
        alignas(64) float tn[kBvhWidth];
        unsigned bits = 0;
        if (p.br[l].all) {
            for (float& v : tn) v = -INFINITY;
            bits = occupied_children(nd);
        } else {
            bits = node_hits<Arch>(nd, p.br[l], p.tmin_box[l], p.best_box[l], tn);
        }
        kept |= bits;
        for (const int c : set_bits(bits)) {
            ch.rays[c] |= 1u << l;
            ch.t[c] = tn[c] < ch.t[c] ? tn[c] : ch.t[c];
        }
    }
    return kept;
}

/// Pushes the children `kept` of `nd`, nearest on top.
[[gnu::always_inline]]
inline void push_children(BvhStack<PacketEntry>& stack, const BvhNode& nd, const ChildRays& ch, unsigned kept,
                          unsigned depth) noexcept {
    const int base = stack.mark();
    for (const int c : set_bits(kept)) stack.push_by_distance(base, {nd.first[c], nd.count[c], ch.t[c], ch.rays[c], depth});
}

/// The spheres of the BVH against the rays of `r` (kRays rays; lanes 2l, 2l + 1 for ray l when
/// `K.paired`), committed into `g`. Returns true when an occlusion query may stop (every valid
/// lane occluded).
template <unsigned F, Walk K, class T, class Arch>
bool bvh_packet(const SphereView<T>& sp, const Bvh& bvh, const RayLanes<T, Arch>& r,
                Gather<T, Arch, K.any_hit>& g) noexcept {
    constexpr int N = kRays<T, Arch, K>;
    PacketRays<N> p = packet_rays<F, K>(bvh, r);
    SlabsFor<Arch, N> slabs;
    const bool grouped = !std::is_same_v<SlabsFor<Arch, N>, NoSlabs> && grouped_fits(p);
    if (grouped) slabs.set(p);
    BvhStack<PacketEntry> stack;
    if (p.live != 0) stack.push({0, 0, -INFINITY, p.live, 0});
    while (!stack.empty()) {
        const PacketEntry e = stack.pop();
        if (!stack.empty()) prefetch_entry(sp, bvh, stack.top().first, stack.top().count);
        const unsigned rays = entering<Arch>(p, e.rays, e.t);
        if (rays == 0) continue;
        if (e.count > 0) {
            if constexpr (K.count) ++visit_counts.leaves, visit_counts.ray_leaves += unsigned(std::popcount(rays));
            if (leaf_hits<F, K>(sp, e.first, e.count, r, g)) return true;
            narrow<K>(p, g);
            continue;
        }
        const BvhNode& nd = bvh.nodes[e.first];
        if constexpr (K.count) ++visit_counts.nodes, visit_counts.ray_nodes += unsigned(std::popcount(rays));
        ChildRays ch;
        const unsigned kept = child_rays<Arch>(nd, p, rays, p.hull && e.depth < kHullLevels, grouped ? &slabs : nullptr, ch);
        push_children(stack, nd, ch, kept, e.depth + 1);
    }
    return false;
}

}  // namespace
}  // namespace lanecast::detail
