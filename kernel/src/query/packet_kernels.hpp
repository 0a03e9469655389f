#pragma once
// Entry kernels behind the packet forms of Scene::intersect and Scene::occluded: general and
// coherent packets (streams: stream_kernels.hpp). A packet of 8 is split into 8/W vectors
// (W = 2..8), or paired into one 16-lane vector on AVX-512 float (two objects per instruction).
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

/// Whether packet_kernel and occluded_kernel walk `p` as vectors (brute force, or the BVH's
/// packet traversal) rather than ray by ray through the BVH.
template <class T, class Arch, class Packet>
inline bool as_vectors(const SceneView<T>& s, const Packet& p, LaneMask mask) noexcept {
    return s.bvh == nullptr || coherent<T, Arch>(p, mask, s.bvh->extent);
}

/// Nearest hits of a packet (general or coherent) with optional intervals; `vectors`:
/// as_vectors(s, p, mask), which the caller may have asked already. `Count`: the BVH walks
/// tally their visits (Walk::count).
template <class T, class Arch, unsigned F, class Packet, bool Count = false>
void packet_query(const SceneView<T>& s, const Packet& p, const IntervalPacket<T>* iv, HitPacket<T>& h,
                  LaneMask mask, bool vectors) noexcept {
    constexpr int step = kStep<T, Arch>;
    const bool ortho = is_ortho<T, F>(p);
    if (!vectors) {
        for (int l = 0; l < kPacketSize; ++l) {
            h.t[l] = std::numeric_limits<T>::infinity(), h.id[l] = -1;
            if (((mask >> l) & 1u) == 0) continue;
            T o[3], d[3], lo, hi;
            packet_ray(p, iv, l, s.epsilon, o, d, lo, hi);
            if (ortho)
                bvh_query<T, Arch, F, Walk{.ortho = true, .count = Count}>(s, o, d, lo, hi, h.t[l], h.id[l]);
            else
                bvh_query<T, Arch, F, Walk{.count = Count}>(s, o, d, lo, hi, h.t[l], h.id[l]);
        }
        return;
    }
    for (int o = 0; o < kPacketSize; o += step) {
        const auto r = packet_lanes<T, Arch>(p, iv, mask, o, s.epsilon);
        auto g = Gather<T, Arch, false>::start(r.tmax);
        if (s.bvh != nullptr) {
            if (ortho)
                bvh_packet_query<F, Walk{.paired = kPaired<T, Arch>, .ortho = true, .count = Count}>(s, r, g);
            else
                bvh_packet_query<F, Walk{.paired = kPaired<T, Arch>, .count = Count}>(s, r, g);
        } else if (ortho) {
            traverse<F, Walk{.paired = kPaired<T, Arch>, .ortho = true}>(s, r, g);
        } else {
            traverse<F, Walk{.paired = kPaired<T, Arch>}>(s, r, g);
        }
        store_hits(unscaled(r, g.t), g.id, h.t + o, h.id + o, step);
    }
}

/// Nearest hits of a packet (general or coherent) with optional intervals.
template <class T, class Arch, unsigned F, class Packet>
void packet_kernel(const SceneView<T>& s, const Packet& p, const IntervalPacket<T>* iv, HitPacket<T>& h,
                   LaneMask mask) noexcept {
    packet_query<T, Arch, F>(s, p, iv, h, mask, as_vectors<T, Arch>(s, p, mask));
}

/// Occlusion of a packet: bit l set iff lane l hits something within its interval; `vectors`
/// and `Count` as for packet_query.
template <class T, class Arch, unsigned F, bool Count = false>
LaneMask occluded_query(const SceneView<T>& s, const RayPacket<T>& p, const IntervalPacket<T>* iv, LaneMask mask,
                        bool vectors) noexcept {
    using S = Simd<T, Arch>;
    constexpr int step = kStep<T, Arch>;
    unsigned out = 0;
    if (!vectors) {
        for (int l = 0; l < kPacketSize; ++l) {
            if (((mask >> l) & 1u) == 0) continue;
            T o[3], d[3], lo, hi, t;
            std::int32_t id;
            packet_ray(p, iv, l, s.epsilon, o, d, lo, hi);
            if (bvh_query<T, Arch, F, Walk{.any_hit = true, .count = Count}>(s, o, d, lo, hi, t, id)) out |= 1u << l;
        }
        return LaneMask(out);
    }
    for (int o = 0; o < kPacketSize; o += step) {
        const auto r = packet_lanes<T, Arch>(p, iv, mask, o, s.epsilon);
        auto g = Gather<T, Arch, true>::start(r.tmax);
        if (xsimd::any(r.valid)) {
            if (s.bvh != nullptr)
                bvh_packet_query<F, Walk{.paired = kPaired<T, Arch>, .any_hit = true, .count = Count}>(s, r, g);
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

/// Occlusion of a packet: bit l set iff lane l hits something within its interval.
template <class T, class Arch, unsigned F>
LaneMask occluded_kernel(const SceneView<T>& s, const RayPacket<T>& p, const IntervalPacket<T>* iv,
                         LaneMask mask) noexcept {
    return occluded_query<T, Arch, F>(s, p, iv, mask, as_vectors<T, Arch>(s, p, mask));
}

}  // namespace
}  // namespace lanecast::detail
