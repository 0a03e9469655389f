#pragma once
// An 8×8 bit matrix in a 64-bit word, byte r holding row r (bit c: column c): the grouped node
// test's rays × children verdicts (bvh_packet_node.hpp).
#include <cstdint>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// The transpose of an 8×8 bit matrix, byte r bit c ↦ byte c bit r: three delta swaps of
/// off-diagonal blocks, 1×1, 2×2, then 4×4 (Warren, "Hacker's Delight", §7-3).
inline std::uint64_t transpose8(std::uint64_t x) noexcept {
    std::uint64_t t = (x ^ (x >> 7)) & 0x00AA00AA00AA00AAull;
    x ^= t ^ (t << 7);
    t = (x ^ (x >> 14)) & 0x0000CCCC0000CCCCull;
    x ^= t ^ (t << 14);
    t = (x ^ (x >> 28)) & 0x00000000F0F0F0F0ull;
    return x ^ t ^ (t << 28);
}

/// Bit c set iff byte c of `x` is not zero: each byte folded onto its low bit, then the eight
/// low bits gathered into the top byte by one multiply (the partial products never overlap).
inline unsigned occupied_bytes(std::uint64_t x) noexcept {
    x |= x >> 4, x |= x >> 2, x |= x >> 1;
    return unsigned(((x & 0x0101010101010101ull) * 0x0102040810204080ull) >> 56);
}

}  // namespace
}  // namespace lanecast::detail
