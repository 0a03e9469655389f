#pragma once
// Entry kernels behind the stream forms of Scene::intersect and Scene::occluded: without a BVH,
// W rays at a time through the brute-force loop (on AVX-512 float streams fill the whole
// 16-lane register); with one, as packets of eight (packet_kernels.hpp), sorted into coherent
// packets where that pays (stream_order.hpp).
#include "query/packet_kernels.hpp"
#include "query/stream_order.hpp"

#include <lanecast/packet.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Ray `i` of a stream with its interval.
template <class T>
inline void stream_ray(const RayStream<T>& rs, std::size_t i, T epsilon, T o[3], T d[3], T& lo, T& hi) noexcept {
    const T* po = rs.origin + i * rs.stride;
    const T* pd = rs.direction + i * rs.stride;
    o[0] = po[0], o[1] = po[1], o[2] = po[2], d[0] = pd[0], d[1] = pd[1], d[2] = pd[2];
    lo = rs.tmin != nullptr ? rs.tmin[i * rs.interval_stride] : epsilon;
    hi = rs.tmax != nullptr ? rs.tmax[i * rs.interval_stride] : std::numeric_limits<T>::infinity();
}

/// W rays of a stream from ray `base` (`count` of them) as lanes, with their intervals.
template <class T, class Arch>
inline RayLanes<T, Arch> stream_lanes(const RayStream<T>& rs, std::size_t base, int count, T epsilon) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    constexpr int W = S::W;
    alignas(64) T ox[W], oy[W], oz[W], dx[W], dy[W], dz[W], lo[W], hi[W];
    for (int l = 0; l < W; ++l) {
        const std::size_t i = base + std::size_t(l < count ? l : 0);
        const T* o = rs.origin + i * rs.stride;
        const T* d = rs.direction + i * rs.stride;
        ox[l] = o[0], oy[l] = o[1], oz[l] = o[2], dx[l] = d[0], dy[l] = d[1], dz[l] = d[2];
        lo[l] = rs.tmin != nullptr ? rs.tmin[i * rs.interval_stride] : epsilon;
        hi[l] = rs.tmax != nullptr ? rs.tmax[i * rs.interval_stride] : std::numeric_limits<T>::infinity();
    }
    const Batch3<T, Arch> o{B::load_aligned(ox), B::load_aligned(oy), B::load_aligned(oz)};
    const Batch3<T, Arch> d{B::load_aligned(dx), B::load_aligned(dy), B::load_aligned(dz)};
    return make_lanes(o, d, S::lanes((1u << count) - 1u, 0), B::load_aligned(lo), B::load_aligned(hi));
}

/// Rays [base, base + n) of a stream (0 < n <= 8) as a packet with their intervals (the
/// scene's epsilon and +inf where the stream gives none); lanes from n on repeat ray `base`.
template <class T>
inline void stream_packet(const RayStream<T>& rs, std::size_t base, int n, T epsilon, RayPacket<T>& p,
                          IntervalPacket<T>& iv) noexcept {
    for (int l = 0; l < kPacketSize; ++l) {
        T o[3], d[3];
        stream_ray(rs, base + std::size_t(l < n ? l : 0), epsilon, o, d, iv.tmin[l], iv.tmax[l]);
        p.ox[l] = o[0], p.oy[l] = o[1], p.oz[l] = o[2], p.dx[l] = d[0], p.dy[l] = d[1], p.dz[l] = d[2];
    }
}

/// Rays `at[0..n)` of a stream (0 < n <= 8) as a packet with their intervals, as stream_packet.
template <class T, class Index>
inline void gathered_packet(const RayStream<T>& rs, const Index* at, int n, T epsilon, RayPacket<T>& p,
                            IntervalPacket<T>& iv) noexcept {
    for (int l = 0; l < kPacketSize; ++l) {
        T o[3], d[3];
        stream_ray(rs, at[l < n ? l : 0], epsilon, o, d, iv.tmin[l], iv.tmax[l]);
        p.ox[l] = o[0], p.oy[l] = o[1], p.oz[l] = o[2], p.dx[l] = d[0], p.dy[l] = d[1], p.dz[l] = d[2];
    }
}

/// One packet of a BVH stream: nearest hits or occlusion of `p`'s first n rays, ray l's answer
/// stored by `put(at(l), …)`. Returns whether the packet walked the tree together.
template <class T, class Arch, unsigned F, Walk K, class At, class Put>
inline bool stream_packet_query(const SceneView<T>& s, const RayPacket<T>& p, const IntervalPacket<T>& iv, int n,
                                At&& at, Put&& put) noexcept {
    const bool vectors = as_vectors<T, Arch>(s, p, lanes_first(n));
    if constexpr (K.any_hit) {
        const unsigned hit = occluded_query<T, Arch, F, K.count>(s, p, &iv, lanes_first(n), vectors);
        for (int l = 0; l < n; ++l) put(at(l), ((hit >> l) & 1u) != 0, T(0), -1);
    } else {
        HitPacket<T> h;
        packet_query<T, Arch, F, RayPacket<T>, K.count>(s, p, &iv, h, lanes_first(n), vectors);
        for (int l = 0; l < n; ++l) put(at(l), false, h.t[l], h.id[l]);
    }
    return vectors;
}

/// Rays [base, base + m) of a stream in ray_order_key order: `order[i]` = key << 32 | position
/// in the range (`tmp`: scratch of m values).
template <class T>
inline void sort_rays(const SceneView<T>& s, const RayStream<T>& rs, std::size_t base, std::size_t m,
                      std::uint64_t* order, std::uint64_t* tmp) noexcept {
    const float cell_scale = float(2 / s.bvh->extent);
    for (std::size_t i = 0; i < m; ++i) {
        const T* o = rs.origin + (base + i) * rs.stride;
        const T* d = rs.direction + (base + i) * rs.stride;
        order[i] = std::uint64_t(ray_order_key(o, d, cell_scale)) << 32 | i;
    }
    sort_by_key(order, tmp, m);
}

/// Whether sorting pays for stream `rs`: at least a quarter of the packets its first
/// kOrderSample rays form once sorted would walk the tree together. A view's rays in any order
/// pass; rays with scattered origins or directions (no sorted packet coherent) do not.
template <class T, class Arch>
inline bool sorting_pays(const SceneView<T>& s, const RayStream<T>& rs) noexcept {
    const std::size_t m = std::min(kOrderSample, rs.count);
    std::uint64_t order[kOrderSample], tmp[kOrderSample];
    sort_rays(s, rs, 0, m, order, tmp);
    std::size_t together = 0, packets = 0;
    for (std::size_t k = 0; k < m; k += kPacketSize, ++packets) {
        const int n = int(std::min<std::size_t>(kPacketSize, m - k));
        std::uint32_t at[kPacketSize];
        for (int l = 0; l < n; ++l) at[l] = std::uint32_t(order[k + std::size_t(l)]);
        RayPacket<T> p;
        IntervalPacket<T> iv;
        gathered_packet(rs, at, n, s.epsilon, p, iv);
        if (as_vectors<T, Arch>(s, p, lanes_first(n))) ++together;
    }
    return 4 * together >= packets;
}

/// Every ray of a stream through the BVH, as packets of eight: walked together where they are
/// coherent (packet_kernel's and occluded_kernel's test), else ray by ray. When sorting pays
/// (sorting_pays), the rays are sorted by ray_order_key (stream_order.hpp), kOrderSegment at a
/// time, so that a view's rays in any order come back together into coherent packets; the
/// order lives in scratch of 16 bytes a ray, and if that cannot be had the rays go unsorted.
/// Otherwise eight consecutive rays at a time, as they come: that keeps a stream coherent in
/// its own order (a view's rays by rows), and costs an incoherent one the sort of one sample.
/// `put(i, occluded, t, id)` stores ray i's answer (nearest: t and id; `K.any_hit`: occluded).
template <class T, class Arch, unsigned F, Walk K, class Put>
inline void bvh_stream(const SceneView<T>& s, const RayStream<T>& rs, Put&& put) noexcept {
    std::unique_ptr<std::uint64_t[]> order;
    const std::size_t segment = std::min(kOrderSegment, rs.count);
    if (rs.count > 2 * kPacketSize && sorting_pays<T, Arch>(s, rs)) order.reset(new (std::nothrow) std::uint64_t[2 * segment]);
    if (order == nullptr) {
        for (std::size_t base = 0; base < rs.count; base += kPacketSize) {
            const int n = int(std::min<std::size_t>(kPacketSize, rs.count - base));
            RayPacket<T> p;
            IntervalPacket<T> iv;
            stream_packet(rs, base, n, s.epsilon, p, iv);
            stream_packet_query<T, Arch, F, K>(s, p, iv, n, [&](int l) { return base + std::size_t(l); }, put);
        }
        return;
    }
    for (std::size_t base = 0; base < rs.count; base += segment) {
        const std::size_t m = std::min(segment, rs.count - base);
        sort_rays(s, rs, base, m, order.get(), order.get() + segment);
        for (std::size_t k = 0; k < m; k += kPacketSize) {
            const int n = int(std::min<std::size_t>(kPacketSize, m - k));
            std::size_t at[kPacketSize];
            for (int l = 0; l < n; ++l) at[l] = base + std::size_t(order[k + std::size_t(l)] & 0xFFFFFFFFu);
            RayPacket<T> p;
            IntervalPacket<T> iv;
            gathered_packet(rs, at, n, s.epsilon, p, iv);
            stream_packet_query<T, Arch, F, K>(s, p, iv, n, [&](int l) { return at[l]; }, put);
        }
    }
}

template <class T, class Arch, unsigned F>
void stream_kernel(const SceneView<T>& s, const RayStream<T>& rs, const HitStream<T>& hs) noexcept {
    using S = Simd<T, Arch>;
    constexpr int W = S::W;
    if (s.bvh != nullptr) {
        bvh_stream<T, Arch, F, Walk{}>(s, rs, [&](std::size_t i, bool, T t, std::int32_t id) {
            if (hs.t != nullptr) hs.t[i * hs.t_stride] = t;
            if (hs.id != nullptr) hs.id[i * hs.id_stride] = id;
        });
        return;
    }
    for (std::size_t base = 0; base < rs.count; base += W) {
        const int count = int(rs.count - base < std::size_t(W) ? rs.count - base : std::size_t(W));
        const auto r = stream_lanes<T, Arch>(rs, base, count, s.epsilon);
        auto g = Gather<T, Arch, false>::start(r.tmax);
        traverse<F>(s, r, g);
        alignas(64) T t[W];
        alignas(64) std::int32_t id[W];
        unscaled(r, g.t).store_aligned(t);
        store_ids(g.id, id);
        for (int l = 0; l < count; ++l) {
            const std::size_t i = base + std::size_t(l);
            if (hs.t != nullptr) hs.t[i * hs.t_stride] = t[l];
            if (hs.id != nullptr) hs.id[i * hs.id_stride] = id[l];
        }
    }
}

template <class T, class Arch, unsigned F>
void occluded_stream_kernel(const SceneView<T>& s, const RayStream<T>& rs, std::uint8_t* out) noexcept {
    using S = Simd<T, Arch>;
    constexpr int W = S::W;
    if (s.bvh != nullptr) {
        bvh_stream<T, Arch, F, Walk{.any_hit = true}>(s, rs, [&](std::size_t i, bool occluded, T, std::int32_t) { out[i] = occluded ? 1 : 0; });
        return;
    }
    for (std::size_t base = 0; base < rs.count; base += W) {
        const int count = int(rs.count - base < std::size_t(W) ? rs.count - base : std::size_t(W));
        const auto r = stream_lanes<T, Arch>(rs, base, count, s.epsilon);
        auto g = Gather<T, Arch, true>::start(r.tmax);
        if (xsimd::any(r.valid)) traverse<F, Walk{.any_hit = true}>(s, r, g);
        const unsigned bits = S::bits(g.hit);
        for (int l = 0; l < count; ++l) out[base + std::size_t(l)] = std::uint8_t((bits >> l) & 1u);
    }
}

}  // namespace
}  // namespace lanecast::detail
