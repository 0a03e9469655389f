#pragma once
// Entry kernels behind Scene::intersect: general packets, coherent packets and streams.
// A packet of 8 is split into 8/W vectors (W = 2..8); a stream is packed W rays at a time,
// so on AVX-512 float streams fill the whole 16-lane register (two packets per instruction).
#include "bvh/bvh_packet.hpp"

#include <lanecast/packet.hpp>

#include <limits>
#include <type_traits>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// A vector twice the packet (16-lane float on AVX-512) runs the packet against two objects
/// at once (traverse.hpp, Fetch<Paired>): lanes 2l and 2l+1 both hold ray l.
template <class T, class Arch>
inline constexpr bool kPaired = Simd<T, Arch>::W == 2 * kPacketSize;
/// Packet lanes one vector covers.
template <class T, class Arch>
inline constexpr int kStep = kPaired<T, Arch> ? kPacketSize : Simd<T, Arch>::W;

/// `kStep` packet values from lane `o` (each value twice when paired).
template <class T, class Arch>
inline Batch<T, Arch> load_lanes(const T* src, int o) noexcept {
    using B = typename Simd<T, Arch>::B;
    if constexpr (kPaired<T, Arch>) {
        alignas(64) T tmp[Simd<T, Arch>::W];
        for (int l = 0; l < kPacketSize; ++l) tmp[2 * l] = tmp[2 * l + 1] = src[l];
        return B::load_aligned(tmp);
    } else {
        return B::load_unaligned(src + o);
    }
}

/// The vector mask of packet lanes `mask` from lane `o` (each bit twice when paired).
template <class T, class Arch>
inline Mask<T, Arch> mask_lanes(LaneMask mask, int o) noexcept {
    if constexpr (kPaired<T, Arch>) {
        unsigned twice = 0;
        for (int l = 0; l < kPacketSize; ++l)
            if ((mask >> l) & 1u) twice |= 3u << (2 * l);
        return Simd<T, Arch>::lanes(twice, 0);
    } else {
        return Simd<T, Arch>::lanes(mask, o);
    }
}

/// Writes `kStep` lanes of t and id; when paired, lane l takes the nearer of the even and odd
/// halves (equal t: the lower id), the two halves having seen the even and odd objects.
template <class T, class Arch>
inline void store_hits(Batch<T, Arch> t, Batch<T, Arch> id, T* t_out, std::int32_t* id_out, int count) noexcept {
    constexpr int W = Simd<T, Arch>::W;
    alignas(64) T ts[W];
    alignas(64) std::int32_t ids[W];
    t.store_aligned(ts);
    store_ids(id, ids);
    if constexpr (kPaired<T, Arch>) {
        for (int l = 0; l < count; ++l) {
            const int e = 2 * l, o = 2 * l + 1;
            const bool odd = ts[o] < ts[e] || (ts[o] == ts[e] && ids[o] < ids[e]);
            t_out[l] = odd ? ts[o] : ts[e], id_out[l] = odd ? ids[o] : ids[e];
        }
    } else {
        for (int l = 0; l < count; ++l) t_out[l] = ts[l], id_out[l] = ids[l];
    }
}

/// Lanes' intervals from lane `o`: the packet's when given, else (epsilon, +inf).
template <class T, class Arch>
inline void interval_lanes(const IntervalPacket<T>* iv, int o, T epsilon, Batch<T, Arch>& tmin,
                           Batch<T, Arch>& tmax) noexcept {
    if (iv != nullptr) {
        tmin = load_lanes<T, Arch>(iv->tmin, o), tmax = load_lanes<T, Arch>(iv->tmax, o);
    } else {
        tmin = Batch<T, Arch>(epsilon), tmax = Simd<T, Arch>::inf();
    }
}

/// The rays of packet `p` (general or coherent) from lane `o`, with their intervals.
template <class T, class Arch, class Packet>
inline RayLanes<T, Arch> packet_lanes(const Packet& p, const IntervalPacket<T>* iv, LaneMask mask, int o,
                                      T epsilon) noexcept {
    using B = typename Simd<T, Arch>::B;
    B tmin, tmax;
    Batch3<T, Arch> d;
    interval_lanes(iv, o, epsilon, tmin, tmax);
    if constexpr (std::is_same_v<Packet, RayPacket<T>>)
        d = {load_lanes<T, Arch>(p.dx, o), load_lanes<T, Arch>(p.dy, o), load_lanes<T, Arch>(p.dz, o)};
    else
        d = {B(p.dx), B(p.dy), B(p.dz)};
    const Batch3<T, Arch> origin{load_lanes<T, Arch>(p.ox, o), load_lanes<T, Arch>(p.oy, o),
                                 load_lanes<T, Arch>(p.oz, o)};
    return make_lanes(origin, d, mask_lanes<T, Arch>(mask, o), tmin, tmax);
}

/// Ray `l` of a packet (general or coherent) with its interval, for the single-ray BVH path.
template <class T, class Packet>
inline void packet_ray(const Packet& p, const IntervalPacket<T>* iv, int l, T epsilon, T o[3], T d[3], T& lo,
                       T& hi) noexcept {
    o[0] = p.ox[l], o[1] = p.oy[l], o[2] = p.oz[l];
    if constexpr (std::is_same_v<Packet, RayPacket<T>>) d[0] = p.dx[l], d[1] = p.dy[l], d[2] = p.dz[l];
    else d[0] = p.dx, d[1] = p.dy, d[2] = p.dz;
    lo = iv != nullptr ? iv->tmin[l] : epsilon;
    hi = iv != nullptr ? iv->tmax[l] : std::numeric_limits<T>::infinity();
}

/// Ray `i` of a stream with its interval.
template <class T>
inline void stream_ray(const RayStream<T>& rs, std::size_t i, T epsilon, T o[3], T d[3], T& lo, T& hi) noexcept {
    const T* po = rs.origin + i * rs.stride;
    const T* pd = rs.direction + i * rs.stride;
    o[0] = po[0], o[1] = po[1], o[2] = po[2], d[0] = pd[0], d[1] = pd[1], d[2] = pd[2];
    lo = rs.tmin != nullptr ? rs.tmin[i * rs.interval_stride] : epsilon;
    hi = rs.tmax != nullptr ? rs.tmax[i * rs.interval_stride] : std::numeric_limits<T>::infinity();
}

/// Orthographic coherent rays, d = (0, 0, −1), take the divide-free solve (stable only).
template <class T, unsigned F, class Packet>
inline bool is_ortho(const Packet& p) noexcept {
    if constexpr (std::is_same_v<Packet, RayPacket<T>>) return false;
    else return p.dx == T(0) && p.dy == T(0) && p.dz == T(-1) && (F & kTextbook) == 0;
}

/// A packet's vector of rays over a BVH scene: the spheres by the packet traversal, then the
/// planes (ties broken by id, as the spheres came out of id order).
/// `K.paired` is the packet's pairing (kPaired).
template <unsigned F, Walk K, class T, class Arch>
inline void bvh_packet_query(const SceneView<T>& s, const RayLanes<T, Arch>& r, Gather<T, Arch, K.any_hit>& g) noexcept {
    if constexpr ((F & kSpheres) != 0) {
        if (!s.bvh->nodes.empty() && bvh_packet<F, K>(s.spheres, *s.bvh, r, g)) return;
    }
    if constexpr ((F & kPlanes) != 0) planes_nearest<K>(s.planes, r, g);
}

/// Nearest hits of a packet (general or coherent) with optional intervals.
template <class T, class Arch, unsigned F, class Packet>
void packet_kernel(const SceneView<T>& s, const Packet& p, const IntervalPacket<T>* iv, HitPacket<T>& h,
                   LaneMask mask) noexcept {
    constexpr int step = kStep<T, Arch>;
    const bool ortho = is_ortho<T, F>(p);
    if (s.bvh != nullptr && !coherent<T>(p, mask, s.bvh->extent)) {
        for (int l = 0; l < kPacketSize; ++l) {
            h.t[l] = std::numeric_limits<T>::infinity(), h.id[l] = -1;
            if (((mask >> l) & 1u) == 0) continue;
            T o[3], d[3], lo, hi;
            packet_ray(p, iv, l, s.epsilon, o, d, lo, hi);
            if (ortho)
                bvh_query<T, Arch, F, Walk{.ortho = true}>(s, o, d, lo, hi, h.t[l], h.id[l]);
            else
                bvh_query<T, Arch, F, Walk{}>(s, o, d, lo, hi, h.t[l], h.id[l]);
        }
        return;
    }
    for (int o = 0; o < kPacketSize; o += step) {
        const auto r = packet_lanes<T, Arch>(p, iv, mask, o, s.epsilon);
        auto g = Gather<T, Arch, false>::start(r.tmax);
        if (s.bvh != nullptr) {
            if (ortho)
                bvh_packet_query<F, Walk{.paired = kPaired<T, Arch>, .ortho = true}>(s, r, g);
            else
                bvh_packet_query<F, Walk{.paired = kPaired<T, Arch>}>(s, r, g);
        } else if (ortho) {
            traverse<F, Walk{.paired = kPaired<T, Arch>, .ortho = true}>(s, r, g);
        } else {
            traverse<F, Walk{.paired = kPaired<T, Arch>}>(s, r, g);
        }
        store_hits(unscaled(r, g.t), g.id, h.t + o, h.id + o, step);
    }
}

/// Occlusion of a packet: bit l set iff lane l hits something within its interval.
template <class T, class Arch, unsigned F>
LaneMask occluded_kernel(const SceneView<T>& s, const RayPacket<T>& p, const IntervalPacket<T>* iv,
                         LaneMask mask) noexcept {
    using S = Simd<T, Arch>;
    constexpr int step = kStep<T, Arch>;
    unsigned out = 0;
    if (s.bvh != nullptr && !coherent<T>(p, mask, s.bvh->extent)) {
        for (int l = 0; l < kPacketSize; ++l) {
            if (((mask >> l) & 1u) == 0) continue;
            T o[3], d[3], lo, hi, t;
            std::int32_t id;
            packet_ray(p, iv, l, s.epsilon, o, d, lo, hi);
            if (bvh_query<T, Arch, F, Walk{.any_hit = true}>(s, o, d, lo, hi, t, id)) out |= 1u << l;
        }
        return LaneMask(out);
    }
    for (int o = 0; o < kPacketSize; o += step) {
        const auto r = packet_lanes<T, Arch>(p, iv, mask, o, s.epsilon);
        auto g = Gather<T, Arch, true>::start(r.tmax);
        if (xsimd::any(r.valid)) {
            if (s.bvh != nullptr)
                bvh_packet_query<F, Walk{.paired = kPaired<T, Arch>, .any_hit = true}>(s, r, g);
            else
                traverse<F, Walk{.paired = kPaired<T, Arch>, .any_hit = true}>(s, r, g);
        }
        const unsigned bits = S::bits(g.hit);
        for (int l = 0; l < step; ++l) {
            const unsigned lane = kPaired<T, Arch> ? ((bits >> (2 * l)) | (bits >> (2 * l + 1))) & 1u : (bits >> l) & 1u;
            out |= lane << (o + l);
        }
    }
    return LaneMask(out);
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
/// ray, so a stream in a coherent order (a view's rays by rows, or as Scene reorders them,
/// stream_order.hpp) gets the packets' speed. `put(i, occluded, t, id)` stores ray i's answer
/// (nearest: t and id; `K.any_hit`: occluded).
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
