#pragma once
// What the packet traversal (bvh_packet.hpp) keeps per ray of its vector: the ray in the boxes'
// float space, its tmin and nearest t as box-space bounds, whether it still walks, and the hull
// the rays share near the root (bvh_packet_box.hpp). Ray l sits in lane kLane<K>·l. The two
// steps here are always inlined, like bvh_packet's others (bvh_packet.hpp says why).
#include "bvh/bvh_packet_box.hpp"
#include "common/set_bits.hpp"

#include <algorithm>
#include <cmath>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Rays in one vector of the packet traversal (kStep of packet_kernels.hpp): a paired vector
/// holds each ray twice, in lanes 2l and 2l + 1 (traverse.hpp, Fetch).
template <class T, class Arch, Walk K>
inline constexpr int kRays = K.paired ? Simd<T, Arch>::W / 2 : Simd<T, Arch>::W;
/// Ray l's (first) lane is kLane·l.
template <Walk K>
inline constexpr int kLane = K.paired ? 2 : 1;

/// The traversal's state per ray; only the `live` rays' entries are set.
template <int N>
struct PacketRays {
    BoxRay br[N];
    float tmin_box[N], best_box[N];  ///< tmin rounded down, the nearest t (at first tmax) up
    unsigned live = 0;               ///< the rays still walking: valid, and not yet occluded
    bool hull = false;               ///< the live rays share one hull (hull_fits)
    PacketBox box;                   ///< that hull, when `hull`
    float hull_tmin = INFINITY;      ///< the least tmin_box of the live rays
    float hull_best = -INFINITY;     ///< the greatest best_box of the live rays
};

/// The box rays of the valid lanes of `r` with their bounds, and their hull if they share one.
template <unsigned F, Walk K, class T, class Arch>
[[gnu::always_inline]]
inline PacketRays<kRays<T, Arch, K>> packet_rays(const Bvh& bvh, const RayLanes<T, Arch>& r) noexcept {
    constexpr int W = Simd<T, Arch>::W;
    alignas(64) T ox[W], oy[W], oz[W], dx[W], dy[W], dz[W], lo[W], hi[W];
    r.o.x.store_aligned(ox), r.o.y.store_aligned(oy), r.o.z.store_aligned(oz);
    r.d.x.store_aligned(dx), r.d.y.store_aligned(dy), r.d.z.store_aligned(dz);
    r.eps.store_aligned(lo), r.tmax.store_aligned(hi);
    const unsigned valid = Simd<T, Arch>::bits(r.valid);
    PacketRays<kRays<T, Arch, K>> p;
    for (int l = 0; l < kRays<T, Arch, K>; ++l) {
        const int k = kLane<K> * l;
        if (((valid >> k) & 1u) == 0) continue;
        const T o[3] = {ox[k], oy[k], oz[k]}, d[3] = {dx[k], dy[k], dz[k]};
        p.br[l] = query_box_ray<T, F>(bvh, o, d);
        p.tmin_box[l] = float_below(double(lo[k]) * p.br[l].to_box);
        p.best_box[l] = float_above(double(hi[k]) * p.br[l].to_box);
        p.live |= 1u << l;
    }
    p.hull = p.live != 0 && hull_fits(p.br, p.live);
    p.box = p.hull ? PacketBox::of(p.br, p.live) : PacketBox{};
    for (const int l : set_bits(p.live)) {
        p.hull_tmin = std::min(p.hull_tmin, p.tmin_box[l]), p.hull_best = std::max(p.hull_best, p.best_box[l]);
    }
    return p;
}

/// After a leaf: an occlusion query stops walking the rays now occluded (either lane of a
/// pair); a nearest query rounds each live ray's nearest t (the nearer lane of a pair) up into
/// box space, and takes the hull's from them.
template <Walk K, class T, class Arch>
[[gnu::always_inline]]
inline void narrow(PacketRays<kRays<T, Arch, K>>& p, const Gather<T, Arch, K.any_hit>& g) noexcept {
    if constexpr (K.any_hit) {
        const unsigned hit = Simd<T, Arch>::bits(g.hit);
        for (int l = 0; l < kRays<T, Arch, K>; ++l)
            if (((hit >> (kLane<K> * l)) & (K.paired ? 3u : 1u)) != 0) p.live &= ~(1u << l);
    } else {
        alignas(64) T ts[Simd<T, Arch>::W];
        g.t.store_aligned(ts);
        p.hull_best = -INFINITY;
        for (const int l : set_bits(p.live)) {
            const T t = K.paired && ts[2 * l + 1] < ts[2 * l] ? ts[2 * l + 1] : ts[kLane<K> * l];
            p.best_box[l] = float_above(double(t) * p.br[l].to_box);
            p.hull_best = std::max(p.hull_best, p.best_box[l]);
        }
    }
}

}  // namespace
}  // namespace lanecast::detail
