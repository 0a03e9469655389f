#pragma once
// What the packet traversal (bvh_packet.hpp) keeps per ray of its vector: the ray in the boxes'
// float space, its tmin and nearest t as box-space bounds, whether it still walks, and the hull
// the rays share near the root (bvh_packet_box.hpp). Ray l sits in lane kLane<K>·l. The two
// steps here are always inlined, like bvh_packet's others (bvh_packet.hpp says why).
#include "bvh/bvh_packet_box.hpp"
#include "common/set_bits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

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

/// Entries of PacketRays's rows: one 16-lane vector, whatever the packet's N rays.
inline constexpr int kRowLanes = 16;

/// The traversal's state per ray; only the `live` rays' entries are set.
template <int N>
struct PacketRays {
    BoxRay br[N];
    /// br's padded origins and reciprocals by ray (entry l: ray l), which the grouped node test
    /// reads as vectors (bvh_packet_node.hpp).
    alignas(64) float o_lo[3][kRowLanes], o_hi[3][kRowLanes], inv[3][kRowLanes];
    alignas(64) float tmin_box[kRowLanes];  ///< tmin rounded down into box units
    alignas(64) float best_box[kRowLanes];  ///< the nearest t (at first tmax) rounded up into box units
    unsigned live = 0;               ///< the rays still walking: valid, and not yet occluded
    bool hull = false;               ///< the live rays share one hull (hull_fits)
    PacketBox box;                   ///< that hull, when `hull`
    float hull_tmin = INFINITY;      ///< the least tmin_box of the live rays
    float hull_best = -INFINITY;     ///< the greatest best_box of the live rays
};

/// Swizzles of a paired vector: each lane with its pair's other lane; lane l from lane 2l.
struct PairSwap {
    static constexpr unsigned get(unsigned i, unsigned) noexcept { return i ^ 1u; }
};
struct EvenLanes {
    static constexpr unsigned get(unsigned i, unsigned n) noexcept { return (2 * i) % n; }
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
    if constexpr (std::is_same_v<T, float>) {
        // Every lane's box ray at once, float_query_box_ray's arithmetic, stored by ray; a
        // float ray's box units are its own, so its bounds are its interval.
        using B = Batch<float, Arch>;
        const auto by_ray = [](B v) {
            if constexpr (K.paired)
                return xsimd::swizzle(v, xsimd::make_batch_constant<xsimd::batch<std::uint32_t, Arch>, EvenLanes>());
            else
                return v;
        };
        const B a[3] = {xsimd::abs(r.o.x), xsimd::abs(r.o.y), xsimd::abs(r.o.z)};
        const B pad = float_box_pad<F>(bvh, a[0], a[1], a[2]);
        const B o[3] = {r.o.x, r.o.y, r.o.z}, d[3] = {r.d.x, r.d.y, r.d.z};
        // As box_ray: a pad, or a shifted origin, that is not finite makes the ray visit every
        // child (|o| + grown is the larger magnitude of o ± grown).
        auto off = !(pad <= B(1e38f));
        for (int k = 0; k < 3; ++k) {
            const B grown = float_grown(a[k], pad);
            by_ray(o[k] + grown).store_aligned(p.o_lo[k]), by_ray(o[k] - grown).store_aligned(p.o_hi[k]);
            by_ray(B(1.0f) / d[k]).store_aligned(p.inv[k]);
            off = off | !(a[k] + grown <= B(3.4028235e38f));
        }
        by_ray(r.eps).store_aligned(p.tmin_box), by_ray(r.tmax).store_aligned(p.best_box);
        const unsigned all = Simd<float, Arch>::bits(off);
        const T* dirs[3] = {dx, dy, dz};
        for (int l = 0; l < kRays<T, Arch, K>; ++l) {
            const int k = kLane<K> * l;
            if (((valid >> k) & 1u) == 0) continue;
            BoxRay& b = p.br[l];
            for (int ax = 0; ax < 3; ++ax) {
                b.o_lo[ax] = p.o_lo[ax][l], b.o_hi[ax] = p.o_hi[ax][l], b.inv[ax] = p.inv[ax][l];
                b.near[ax] = std::signbit(dirs[ax][k]) ? ax + 3 : ax;
            }
            b.to_box = 1, b.all = ((all >> k) & 1u) != 0;
            p.live |= 1u << l;
        }
    } else {
        // Rows are read as whole vectors: the entries of rays that are not live must hold values.
        for (int a = 0; a < 3; ++a) std::fill_n(p.o_lo[a], kRowLanes, 0.0f), std::fill_n(p.o_hi[a], kRowLanes, 0.0f);
        for (int a = 0; a < 3; ++a) std::fill_n(p.inv[a], kRowLanes, 0.0f);
        std::fill_n(p.tmin_box, kRowLanes, 0.0f), std::fill_n(p.best_box, kRowLanes, 0.0f);
        for (int l = 0; l < kRays<T, Arch, K>; ++l) {
            const int k = kLane<K> * l;
            if (((valid >> k) & 1u) == 0) continue;
            const T o[3] = {ox[k], oy[k], oz[k]}, d[3] = {dx[k], dy[k], dz[k]};
            BoxRay& b = p.br[l];
            b = query_box_ray<T, F>(bvh, o, d);
            for (int ax = 0; ax < 3; ++ax) p.o_lo[ax][l] = b.o_lo[ax], p.o_hi[ax][l] = b.o_hi[ax], p.inv[ax][l] = b.inv[ax];
            p.tmin_box[l] = float_below(double(lo[k]) * b.to_box);
            p.best_box[l] = float_above(double(hi[k]) * b.to_box);
            p.live |= 1u << l;
        }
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
    } else if constexpr (std::is_same_v<T, float>) {
        // A float ray's box units are its own (BoxRay::to_box = 1) and float_above of a float is
        // itself: the nearest t of each ray is its lane's (paired: the nearer of its two).
        using B = Batch<T, Arch>;
        B t = g.t;
        if constexpr (K.paired) {
            using U = xsimd::batch<std::uint32_t, Arch>;
            t = xsimd::min(t, xsimd::swizzle(t, xsimd::make_batch_constant<U, PairSwap>()));
            t = xsimd::swizzle(t, xsimd::make_batch_constant<U, EvenLanes>());
        }
        t.store_aligned(p.best_box);  // every ray's entry; only the live rays' are read
        p.hull_best = -INFINITY;
        for (const int l : set_bits(p.live)) p.hull_best = std::max(p.hull_best, p.best_box[l]);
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
