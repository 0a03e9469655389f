#pragma once
// Entry kernels behind Scene::intersect: general packets, coherent packets and streams.
// A packet of 8 is split into 8/W vectors (W = 2..8); a stream is packed W rays at a time,
// so on AVX-512 float streams fill the whole 16-lane register (two packets per instruction).
#include "traverse.hpp"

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
inline typename Simd<T, Arch>::B load_lanes(const T* src, int o) noexcept {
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
inline typename Simd<T, Arch>::M mask_lanes(LaneMask mask, int o) noexcept {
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
inline void store_hits(typename Simd<T, Arch>::B t, typename Simd<T, Arch>::B id, T* t_out,
                       std::int32_t* id_out, int count) noexcept {
    constexpr int W = Simd<T, Arch>::W;
    alignas(64) T ts[W], ids[W];
    t.store_aligned(ts);
    id.store_aligned(ids);
    if constexpr (kPaired<T, Arch>) {
        for (int l = 0; l < count; ++l) {
            const int e = 2 * l, o = 2 * l + 1;
            const bool odd = ts[o] < ts[e] || (ts[o] == ts[e] && ids[o] < ids[e]);
            t_out[l] = odd ? ts[o] : ts[e], id_out[l] = std::int32_t(odd ? ids[o] : ids[e]);
        }
    } else {
        for (int l = 0; l < count; ++l) t_out[l] = ts[l], id_out[l] = std::int32_t(ids[l]);
    }
}

template <class T, class Arch, unsigned F>
void packet_kernel(const SceneView<T>& s, const RayPacket<T>& p, HitPacket<T>& h, LaneMask mask) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    constexpr int step = kStep<T, Arch>;
    for (int o = 0; o < kPacketSize; o += step) {
        const auto r = make_lanes<T, Arch>(load_lanes<T, Arch>(p.ox, o), load_lanes<T, Arch>(p.oy, o),
                                           load_lanes<T, Arch>(p.oz, o), load_lanes<T, Arch>(p.dx, o),
                                           load_lanes<T, Arch>(p.dy, o), load_lanes<T, Arch>(p.dz, o),
                                           mask_lanes<T, Arch>(mask, o), s.epsilon);
        B best_t = S::inf(), best_id(T(-1));
        traverse<T, Arch, F, kPaired<T, Arch>>(s, r, best_t, best_id);
        store_hits<T, Arch>(unscaled(r, best_t), best_id, h.t + o, h.id + o, step);
    }
}

/// Shared direction: d and d·d are broadcast once. The orthographic direction (0, 0, −1)
/// with the stable formulation takes the hoisted orthographic solve (ortho_solve.hpp).
template <class T, class Arch, unsigned F>
void coherent_kernel(const SceneView<T>& s, const CoherentPacket<T>& p, HitPacket<T>& h,
                     LaneMask mask) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    constexpr int step = kStep<T, Arch>;
    const bool ortho = p.dx == T(0) && p.dy == T(0) && p.dz == T(-1) && (F & kTextbook) == 0;
    for (int o = 0; o < kPacketSize; o += step) {
        const auto r = make_lanes<T, Arch>(load_lanes<T, Arch>(p.ox, o), load_lanes<T, Arch>(p.oy, o),
                                           load_lanes<T, Arch>(p.oz, o), B(p.dx), B(p.dy), B(p.dz),
                                           mask_lanes<T, Arch>(mask, o), s.epsilon);
        B best_t = S::inf(), best_id(T(-1));
        if (ortho)
            traverse<T, Arch, F, kPaired<T, Arch>, true>(s, r, best_t, best_id);
        else
            traverse<T, Arch, F, kPaired<T, Arch>>(s, r, best_t, best_id);
        store_hits<T, Arch>(unscaled(r, best_t), best_id, h.t + o, h.id + o, step);
    }
}

template <class T, class Arch, unsigned F>
void stream_kernel(const SceneView<T>& s, const Ray<T>* rays, Hit<T>* hits, std::size_t n) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    constexpr int W = S::W;
    for (std::size_t base = 0; base < n; base += W) {
        const int count = int(n - base < std::size_t(W) ? n - base : std::size_t(W));
        alignas(64) T ox[W], oy[W], oz[W], dx[W], dy[W], dz[W], t[W];
        std::int32_t id[W];
        for (int l = 0; l < W; ++l) {
            const Ray<T>& ray = rays[base + std::size_t(l < count ? l : 0)];
            ox[l] = ray.ox, oy[l] = ray.oy, oz[l] = ray.oz, dx[l] = ray.dx, dy[l] = ray.dy, dz[l] = ray.dz;
        }
        const auto r = make_lanes<T, Arch>(B::load_aligned(ox), B::load_aligned(oy), B::load_aligned(oz),
                                           B::load_aligned(dx), B::load_aligned(dy), B::load_aligned(dz),
                                           S::lanes((1u << count) - 1u, 0), s.epsilon);
        B best_t = S::inf(), best_id(T(-1));
        traverse<T, Arch, F>(s, r, best_t, best_id);
        unscaled(r, best_t).store_aligned(t);
        alignas(64) T ids[W];
        best_id.store_aligned(ids);
        for (int l = 0; l < count; ++l) id[l] = std::int32_t(ids[l]);
        for (int l = 0; l < count; ++l) hits[base + std::size_t(l)] = Hit<T>{t[l], id[l]};
    }
}

}  // namespace
}  // namespace lanecast::detail
