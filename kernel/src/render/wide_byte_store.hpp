#pragma once
// A vector store of two full rows of display bytes (16 lanes = 2 rows × 8 pixels) for the tile
// kernels, where the ISA has one. AVX-512: the 16 pixels with one gather from the 4-byte
// palette, one byte shuffle per 128-bit lane (4 pixels → 12 bytes) and four masked 12-byte
// stores, instead of 16 scalar copies. Its function carries its own target, so this header
// compiles in every ISA file; only the AVX-512 kernels name it.
#include <xsimd/xsimd.hpp>

#include <immintrin.h>

#include <cstdint>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

template <class Arch>
struct WideByteStore {
    static constexpr bool available = false;
    static void two_rows(const std::uint8_t*, const std::int32_t*, std::uint8_t*, std::uint8_t*) noexcept {}
};

template <>
struct WideByteStore<xsimd::avx512bw> {
    static constexpr bool available = true;
    /// ids: 16 lane ids (−1 = miss), row-major 2×8; row0/row1: the two rows' first byte.
    __attribute__((target("avx512f,avx512bw,avx512vl"))) static void two_rows(const std::uint8_t* palette,
                                                                               const std::int32_t* ids,
                                                                               std::uint8_t* row0,
                                                                               std::uint8_t* row1) noexcept {
        const __m512i idx = _mm512_add_epi32(_mm512_load_si512(ids), _mm512_set1_epi32(1));
        const __m512i px = _mm512_i32gather_epi32(idx, palette, 4);
        const __m512i pack = _mm512_broadcast_i32x4(
            _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -128, -128, -128, -128));
        const __m512i rgb = _mm512_shuffle_epi8(px, pack);
        constexpr __mmask16 k12 = 0x0FFF;
        _mm_mask_storeu_epi8(row0, k12, _mm512_castsi512_si128(rgb));
        _mm_mask_storeu_epi8(row0 + 12, k12, _mm512_extracti32x4_epi32(rgb, 1));
        _mm_mask_storeu_epi8(row1, k12, _mm512_extracti32x4_epi32(rgb, 2));
        _mm_mask_storeu_epi8(row1 + 12, k12, _mm512_extracti32x4_epi32(rgb, 3));
    }
};

}  // namespace
}  // namespace lanecast::detail
