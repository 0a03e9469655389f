// Morton codes by bit interleaving, an LSD radix sort of (code, position) pairs, and the
// records gathered into that order.
#include "bvh/bvh_morton.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace lanecast::detail {

namespace {

// The 10 low bits of v spread to every third bit (bit i to bit 3i).
std::uint32_t spread(std::uint32_t v) noexcept {
    v &= 0x3FFu;
    v = (v | (v << 16)) & 0x030000FFu;
    v = (v | (v << 8)) & 0x0300F00Fu;
    v = (v | (v << 4)) & 0x030C30C3u;
    v = (v | (v << 2)) & 0x09249249u;
    return v;
}

}  // namespace

std::vector<std::uint32_t> morton_sort(std::vector<BvhPrim>& prims) {
    const std::size_t n = prims.size();
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const BvhPrim& p : prims)
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], double(p.c[a])), hi[a] = std::max(hi[a], double(p.c[a]));
    // In double: finite float centroids can span more than float's range.
    double scale[3];
    for (int a = 0; a < 3; ++a) scale[a] = hi[a] > lo[a] ? 1024.0 / (hi[a] - lo[a]) : 0.0;
    std::vector<std::uint64_t> keys(n), tmp(n);
    for (std::size_t k = 0; k < n; ++k) {
        std::uint32_t code = 0;
        for (int a = 0; a < 3; ++a) {
            const double q = (double(prims[k].c[a]) - lo[a]) * scale[a];
            code |= spread(std::uint32_t(std::min(q, 1023.0))) << (2 - a);
        }
        keys[k] = std::uint64_t(code) << 32 | k;
    }
    // Three stable passes of 10 bits over the code (bits 32..61 of the key).
    for (int shift = 32; shift < 62; shift += 10) {
        std::array<std::size_t, 1024> start{};
        for (const std::uint64_t key : keys) start[(key >> shift) & 0x3FFu] += 1;
        std::size_t sum = 0;
        for (std::size_t& s : start) sum += s, s = sum - s;
        for (const std::uint64_t key : keys) tmp[start[(key >> shift) & 0x3FFu]++] = key;
        keys.swap(tmp);
    }
    tmp = {};
    // A gather, not a walk along the permutation's cycles (which would save this copy of the
    // records): each step of a cycle waits for the previous one's load from memory, while the
    // gather's loads are independent (measured: the cycle walk took 10 % of a 10^6-sphere build).
    std::vector<BvhPrim> sorted(n);
    for (std::size_t k = 0; k < n; ++k) sorted[k] = prims[std::size_t(keys[k] & 0xFFFFFFFFu)];
    prims.swap(sorted);
    std::vector<std::uint32_t> codes(n);
    for (std::size_t k = 0; k < n; ++k) codes[k] = std::uint32_t(keys[k] >> 32);
    return codes;
}

}  // namespace lanecast::detail
