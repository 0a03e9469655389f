#pragma once
// Whether a packet's rays walk the BVH together (bvh_packet.hpp) or one by one: the test that
// picks the path. It only steers speed: both paths give the same answers.
#include "bvh/bvh_traverse.hpp"

#include <lanecast/packet.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <type_traits>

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
inline bool coherent_lanes(const Packet& p, LaneMask mask, double extent) noexcept {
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

/// The sign bits of the lanes of `v` (movemask where the ISA has it).
template <class A>
inline unsigned sign_bits(xsimd::batch<float, A> v) noexcept {
    if constexpr (std::is_same_v<A, xsimd::avx2>)
        return unsigned(_mm256_movemask_ps(v));
    else
        return unsigned(_mm_movemask_ps(v));
}

/// The least and the greatest lane of `v` over the lanes of `live` (a bit per lane).
template <class A>
inline void lane_range(xsimd::batch<float, A> v, unsigned live, float& lo, float& hi) noexcept {
    alignas(32) float a[xsimd::batch<float, A>::size];
    v.store_aligned(a);
    lo = INFINITY, hi = -INFINITY;
    for (const int l : set_bits(live)) lo = std::min(lo, a[l]), hi = std::max(hi, a[l]);
}

/// coherent_lanes for 8 float rays in one vector of BoxArch (8 lanes on AVX2 and AVX-512), each
/// lane's terms in float: the same test, whose decision float rounding of d/m (or an |o| sum
/// beyond float's range, a lane then ignored) can change at the margins, which changes only
/// the speed. Lanes beyond float's range or with a zero direction are ignored, as there.
template <class Arch>
inline bool coherent_float(const RayPacket<float>& p, LaneMask mask, double extent) noexcept {
    using A = BoxArch<Arch>;
    using F = xsimd::batch<float, A>;
    static_assert(F::size == kPacketSize, "one vector holds the packet");
    const F ox = F::load_unaligned(p.ox), oy = F::load_unaligned(p.oy), oz = F::load_unaligned(p.oz);
    const F d[3] = {F::load_unaligned(p.dx), F::load_unaligned(p.dy), F::load_unaligned(p.dz)};
    const F m = xsimd::max(xsimd::abs(d[0]), xsimd::max(xsimd::abs(d[1]), xsimd::abs(d[2])));
    const F big(FLT_MAX);
    const unsigned live = unsigned(mask) &
                          lane_bits<A>((m > F(0.0f)) & (m <= big) & (xsimd::abs(ox) + xsimd::abs(oy) + xsimd::abs(oz) <= big));
    if (live == 0) return true;
    const F o[3] = {ox, oy, oz};
    for (int a = 0; a < 3; ++a) {
        const unsigned negative = sign_bits<A>(d[a]) & live;  // −0 counts as negative
        if (negative != 0 && negative != live) return false;
        float lo, hi, dlo, dhi;
        lane_range<A>(o[a], live, lo, hi);
        lane_range<A>(d[a] / m, live, dlo, dhi);
        if (double(hi) - double(lo) > extent / 64 || dhi - dlo > 0.125f) return false;
    }
    return true;
}

/// Whether the active rays of `p` walk the tree together (coherent_lanes).
template <class T, class Arch, class Packet>
inline bool coherent(const Packet& p, LaneMask mask, double extent) noexcept {
    if constexpr (std::is_same_v<Packet, RayPacket<float>> && xsimd::batch<float, BoxArch<Arch>>::size == kPacketSize)
        return coherent_float<Arch>(p, mask, extent);
    else
        return coherent_lanes<T>(p, mask, extent);
}

}  // namespace
}  // namespace lanecast::detail
