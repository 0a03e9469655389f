#pragma once
// The order in which a BVH stream's rays are cut into packets (stream_kernels.hpp): rays sorted,
// a chunk at a time, by direction octant, origin cell and direction cell, so that rays which
// would walk the tree together land in one packet even when the stream holds them far apart
// (a view's rays in random order). Only the order of the work changes: each ray's answer is its
// own whichever packet carries it (every packet path equals brute force), and answers go back
// to their rays' slots.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// The rays whose sorted order decides whether a stream is sorted at all: 1024 keys and their
/// positions, 16 KiB of stack.
inline constexpr std::size_t kOrderSample = 1024;
/// The most rays sorted as one: longer streams are sorted a segment at a time (16 bytes of
/// scratch per ray, 16 MiB at most).
inline constexpr std::size_t kOrderSegment = std::size_t(1) << 20;

/// Spreads the low 7 bits of `v` to every third bit (bits 0, 3, …, 18).
inline std::uint32_t spread3(std::uint32_t v) noexcept {
    std::uint32_t x = v & 0x7Fu;
    x = (x | (x << 8)) & 0x0000F00Fu;
    x = (x | (x << 4)) & 0x000C30C3u;
    x = (x | (x << 2)) & 0x00249249u;
    return x;
}

/// A ray's sort key (30 bits), most significant first: the octant of its direction (3 bits,
/// −0 negative), its origin's cell on a 4³ grid over [−extent, extent)³ (6 bits, clamped;
/// `cell_scale` = 2/extent) and its direction's cell, |d| / max|d| on a 128³ grid, as a Morton
/// code (21 bits). In float whatever T: the key only orders the work. Rays that are not finite
/// or have a zero direction get the largest key (they miss either way).
template <class T>
inline std::uint32_t ray_order_key(const T o[3], const T d[3], float cell_scale) noexcept {
    const float a[3] = {std::fabs(float(d[0])), std::fabs(float(d[1])), std::fabs(float(d[2]))};
    const float m = std::max(a[0], std::max(a[1], a[2]));  // a NaN may be dropped here: tested below
    const float s = std::fabs(float(o[0])) + std::fabs(float(o[1])) + std::fabs(float(o[2]));
    const bool finite = a[0] <= FLT_MAX && a[1] <= FLT_MAX && a[2] <= FLT_MAX && s <= FLT_MAX;
    if (!finite || !(m > 0)) return 0x3FFFFFFFu;
    std::uint32_t octant = 0, cell = 0, dir = 0;
    for (int k = 0; k < 3; ++k) {
        octant |= std::uint32_t(std::signbit(d[k]) ? 1u : 0u) << k;
        const float c = float(o[k]) * cell_scale + 2.0f;  // NaN (0·inf at a tiny extent) goes to cell 0
        cell |= std::uint32_t(c >= 0.0f ? std::min(c, 3.5f) : 0.0f) << (2 * k);
        dir |= spread3(std::uint32_t(a[k] / m * 127.99f)) << k;  // a[k]/m <= 1: below 128 (1/m may overflow)
    }
    return octant << 27 | cell << 21 | dir;
}

/// Sorts `n` values by their bits [32, 62), keeping the order of equal keys (an LSD radix sort,
/// three 10-bit digits; `tmp` is scratch of the same size).
inline void sort_by_key(std::uint64_t* v, std::uint64_t* tmp, std::size_t n) noexcept {
    std::uint32_t count[1024];
    for (int pass = 0; pass < 3; ++pass) {
        const int shift = 32 + 10 * pass;
        std::fill(std::begin(count), std::end(count), 0u);
        for (std::size_t i = 0; i < n; ++i) ++count[(v[i] >> shift) & 1023u];
        std::uint32_t sum = 0;
        for (std::uint32_t& c : count) {
            const std::uint32_t here = c;
            c = sum, sum += here;
        }
        for (std::size_t i = 0; i < n; ++i) tmp[count[(v[i] >> shift) & 1023u]++] = v[i];
        std::copy(tmp, tmp + n, v);
    }
}

}  // namespace
}  // namespace lanecast::detail
