#pragma once
// The 8 children of a node against all rays of a packet at once, below the hull levels of the
// packet traversal (bvh_packet.hpp). The rays' slab terms sit in "groups": one vector holds R
// rays, each repeated over the 8 lanes of its children (R = 2 on a 16-lane AVX-512 vector, 1 on
// AVX2), so a node costs N/R vector slab tests instead of N, and the answer comes out as one
// 64-bit matrix (byte r: the children ray r keeps), transposed into the rays entering each child.
//
// Each (ray, child) pair sees exactly node_hits's arithmetic (bvh_traverse.hpp): the same
// planes, padded origins, reciprocals, NaN-dropping max/min order and 1 + 2γ₃ widening, so it
// keeps the same children with the same entry distances, and the walk is the one the per-ray
// test gives. Rays that do not enter the node get a NaN nearest t: no comparison keeps them.
#include "bvh/bvh_packet_rays.hpp"
#include "bvh/bvh_traverse.hpp"
#include "common/bit_matrix.hpp"

#include <immintrin.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Rays per vector of the grouped test: 2 on AVX-512, 1 on AVX2, 0 where a vector holds fewer
/// than a node's 8 children (SSE4.2 keeps the per-ray test).
template <class Arch>
inline constexpr int kGroupRays = int(xsimd::batch<float, Arch>::size) / kBvhWidth;

/// Lane i of group g takes ray g·R + i/8 (a swizzle index: xsimd::make_batch_constant).
template <int G, int R>
struct GroupLane {
    static constexpr unsigned get(unsigned i, unsigned) noexcept { return unsigned(G * R) + i / kBvhWidth; }
};

/// Per-ray values `v` (N of them, padded to a vector) as group `G`'s vector.
template <class Arch, int G>
[[gnu::always_inline]]
inline xsimd::batch<float, Arch> group_values(xsimd::batch<float, Arch> v) noexcept {
    using U = xsimd::batch<std::uint32_t, Arch>;
    return xsimd::swizzle(v, xsimd::make_batch_constant<U, GroupLane<G, kGroupRays<Arch>>>());
}

/// A node's slab plane row (8 children) repeated over the R rays of a group.
template <class Arch>
[[gnu::always_inline]]
inline xsimd::batch<float, Arch> plane_row(const float* row) noexcept {
    if constexpr (kGroupRays<Arch> == 2)
        return _mm512_broadcast_f32x8(_mm256_load_ps(row));
    else
        return xsimd::batch<float, Arch>::load_aligned(row);
}

/// The slab terms of the N rays of a packet in groups, set once per packet. Built only when the
/// rays share one octant and every pad is finite (grouped_fits), so one near plane per axis
/// serves them all.
template <class Arch, int N>
struct PacketSlabs {
    using F = xsimd::batch<float, Arch>;
    static constexpr int R = kGroupRays<Arch>;
    static constexpr int G = N / R;  ///< groups
    static_assert(R >= 1 && N % R == 0, "the grouped test needs whole groups");
    alignas(64) float o_near[3][G][F::size], o_far[3][G][F::size], inv[3][G][F::size], tmin[G][F::size];
    int near[3];  ///< the near plane per axis (BoxRay::near), shared by the rays

    /// Sets the groups from the rows of `p` (grouped_fits(p) holds).
    void set(const PacketRays<N>& p) noexcept {
        const int first = std::countr_zero(p.live);
        for (int a = 0; a < 3; ++a) near[a] = p.br[first].near[a];
        fill(p, std::make_integer_sequence<int, G>());
    }

private:
    template <int... Gs>
    void fill(const PacketRays<N>& p, std::integer_sequence<int, Gs...>) noexcept {
        for (int a = 0; a < 3; ++a) {
            const bool lower = near[a] < 3;  // the near plane is the lower one, the far the upper
            const F n = F::load_aligned(lower ? p.o_lo[a] : p.o_hi[a]), f = F::load_aligned(lower ? p.o_hi[a] : p.o_lo[a]);
            const F v = F::load_aligned(p.inv[a]);
            ((group_values<Arch, Gs>(n).store_aligned(o_near[a][Gs])), ...);
            ((group_values<Arch, Gs>(f).store_aligned(o_far[a][Gs])), ...);
            ((group_values<Arch, Gs>(v).store_aligned(inv[a][Gs])), ...);
        }
        const F t = F::load_aligned(p.tmin_box);
        ((group_values<Arch, Gs>(t).store_aligned(tmin[Gs])), ...);
    }
};

/// Where no group fits a vector (SSE4.2): nothing to set, and child_rays tests ray by ray.
struct NoSlabs {
    template <int N>
    void set(const PacketRays<N>&) noexcept {}
};

/// The grouped terms of N rays on `Arch`, or NoSlabs.
template <class Arch, int N>
using SlabsFor = std::conditional_t<(kGroupRays<Arch> >= 1 && N % std::max(kGroupRays<Arch>, 1) == 0),
                                    PacketSlabs<Arch, N>, NoSlabs>;

/// Whether the live rays of `p` can be grouped: every pad finite, one octant.
template <int N>
inline bool grouped_fits(const PacketRays<N>& p) noexcept {
    if (p.live == 0) return false;
    const int first = std::countr_zero(p.live);
    for (const int l : set_bits(p.live)) {
        if (p.br[l].all) return false;
        for (int a = 0; a < 3; ++a)
            if (p.br[l].near[a] != p.br[first].near[a]) return false;
    }
    return true;
}

/// Group `Gi`'s slab test against a node's near and far plane rows (plane_row):
/// the children each of its rays keeps as bits (8 per ray, ray order), and `acc` lowered to the
/// entry distance where a ray keeps a child.
template <class Arch, int N, int Gi>
[[gnu::always_inline]]
inline std::uint64_t group_test(const PacketSlabs<Arch, N>& s, const xsimd::batch<float, Arch> (&near_rows)[3],
                                const xsimd::batch<float, Arch> (&far_rows)[3], xsimd::batch<float, Arch> best,
                                xsimd::batch<float, Arch>& acc) noexcept {
    using F = xsimd::batch<float, Arch>;
    F lo = F(-INFINITY), hi = F(INFINITY);
    for (int a = 0; a < 3; ++a) {
        const F inv = F::load_aligned(s.inv[a][Gi]);
        const F tn = (near_rows[a] - F::load_aligned(s.o_near[a][Gi])) * inv;
        const F tf = (far_rows[a] - F::load_aligned(s.o_far[a][Gi])) * inv;
        lo = xsimd::max(tn, lo);  // a NaN tn is dropped (max returns its second operand), as in node_hits
        hi = xsimd::min(tf, hi);
    }
    const F far = hi * F(kExitWiden);
    const auto keep = (lo <= far) & (lo <= group_values<Arch, Gi>(best)) & (far > F::load_aligned(s.tmin[Gi]));
    acc = xsimd::min(acc, xsimd::select(keep, lo, F(INFINITY)));
    return std::uint64_t(Simd<float, Arch>::bits(keep)) << (Gi * kGroupRays<Arch> * kBvhWidth);
}

/// Every group's slab test (group_test), their ray-by-child bits side by side.
template <class Arch, int N, int... Gs>
[[gnu::always_inline]]
inline std::uint64_t group_tests(const PacketSlabs<Arch, N>& s, const xsimd::batch<float, Arch> (&near_rows)[3],
                                 const xsimd::batch<float, Arch> (&far_rows)[3], xsimd::batch<float, Arch> best,
                                 xsimd::batch<float, Arch>& acc, std::integer_sequence<int, Gs...>) noexcept {
    return (group_test<Arch, N, Gs>(s, near_rows, far_rows, best, acc) | ...);
}

/// The nearest t of each ray (`best_box`, 8 entries) in lanes 0..7, NaN for the rays not in
/// `rays`.
template <class Arch, int N>
[[gnu::always_inline]]
inline xsimd::batch<float, Arch> entering_best(const float* best_box, unsigned rays) noexcept {
    using F = xsimd::batch<float, Arch>;
    constexpr float nan = std::numeric_limits<float>::quiet_NaN();
    if constexpr (kGroupRays<Arch> == 2) {
        return _mm512_mask_loadu_ps(_mm512_set1_ps(nan), __mmask16(rays & 0xFFu), best_box);
    } else {
        using I = xsimd::batch<std::int32_t, Arch>;
        alignas(32) static constexpr std::int32_t bit[kBvhWidth] = {1, 2, 4, 8, 16, 32, 64, 128};
        const I in = xsimd::select((I(std::int32_t(rays)) & I::load_aligned(bit)) != I(0), I(-1), I(0));
        const I t = xsimd::bitwise_cast<I>(F::load_unaligned(best_box)), no = xsimd::bitwise_cast<I>(F(nan));
        return xsimd::bitwise_cast<F>((t & in) | (no & ~in));
    }
}

/// Which of `rays` enter each child of `nd` (`child_rays[c]`, a ray mask) and the least entry
/// distance among them (`child_t[c]`, +inf where none does); `best_box` holds each ray's nearest t
/// in box units. Returns the children some ray enters; an empty slot is never one of them (its
/// lower planes +inf and upper −inf give an entry of +inf and an exit of −inf on every ray).
template <class Arch, int N>
[[gnu::always_inline]]
inline unsigned grouped_children(const BvhNode& nd, const PacketSlabs<Arch, N>& s, const float* best_box,
                             unsigned rays, float* child_t, unsigned* child_rays) noexcept {
    using F = xsimd::batch<float, Arch>;
    const F best = entering_best<Arch, N>(best_box, rays);
    F near_rows[3], far_rows[3];
    for (int a = 0; a < 3; ++a) {
        const int np = s.near[a], fp = np < 3 ? a + 3 : a;
        near_rows[a] = plane_row<Arch>(nd.box[np]), far_rows[a] = plane_row<Arch>(nd.box[fp]);
    }
    F acc(INFINITY);
    const std::uint64_t m = group_tests(s, near_rows, far_rows, best, acc, std::make_integer_sequence<int, PacketSlabs<Arch, N>::G>());
    if constexpr (kGroupRays<Arch> == 2) {
        const __m512 v = acc;
        _mm256_store_ps(child_t, _mm256_min_ps(_mm512_castps512_ps256(v), _mm512_extractf32x8_ps(v, 1)));
    } else {
        acc.store_aligned(child_t);
    }
    const std::uint64_t by_child = transpose8(m);
    for (int c = 0; c < kBvhWidth; ++c) child_rays[c] = unsigned(by_child >> (8 * c)) & 0xFFu;
    return occupied_bytes(by_child);
}

}  // namespace
}  // namespace lanecast::detail
