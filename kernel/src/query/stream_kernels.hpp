#pragma once
// Entry kernels behind the stream forms of Scene::intersect and Scene::occluded: without a BVH,
// W rays at a time through the brute-force loop (on AVX-512 float streams fill the whole
// 16-lane register); with one, eight consecutive rays at a time as a packet (packet_kernels.hpp).
#include "query/packet_kernels.hpp"

#include <lanecast/packet.hpp>

#include <cstdint>
#include <limits>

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

/// Every ray of a stream through the BVH, eight consecutive rays at a time as a packet: walked
/// together where they are coherent (packet_kernel's and occluded_kernel's test), else ray by
/// ray, so a stream in a coherent order (a view's rays by rows) gets the packets' speed.
/// `put(i, occluded, t, id)` stores ray i's answer (nearest: t and id; `K.any_hit`: occluded).
template <class T, class Arch, unsigned F, Walk K, class Put>
inline void bvh_stream(const SceneView<T>& s, const RayStream<T>& rs, Put&& put) noexcept {
    for (std::size_t base = 0; base < rs.count; base += kPacketSize) {
        const int n = int(rs.count - base < std::size_t(kPacketSize) ? rs.count - base : std::size_t(kPacketSize));
        RayPacket<T> p;
        IntervalPacket<T> iv;
        stream_packet(rs, base, n, s.epsilon, p, iv);
        if constexpr (K.any_hit) {
            const unsigned hit = occluded_kernel<T, Arch, F>(s, p, &iv, lanes_first(n));
            for (int l = 0; l < n; ++l) put(base + std::size_t(l), ((hit >> l) & 1u) != 0, T(0), -1);
        } else {
            HitPacket<T> h;
            packet_kernel<T, Arch, F>(s, p, &iv, h, lanes_first(n));
            for (int l = 0; l < n; ++l) put(base + std::size_t(l), false, h.t[l], h.id[l]);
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
