// Internal helpers of the packet traversal, tested directly because the traversal's own suites
// could not see every error in them: the 8×8 bit-matrix steps of the grouped node test
// (kernel/src/common/bit_matrix.hpp), the float rays' box pad (kernel/src/bvh/float_pad.hpp),
// which must never be smaller than the double pad it replaces (a pad too small by a few ulps
// would lose only rays that graze a box, which random scenes almost never have), and the
// stream sort's Morton spread and radix sort (kernel/src/query/stream_order.hpp), whose errors
// would only slow streams down.
#include "bvh/float_pad.hpp"
#include "common/bit_matrix.hpp"
#include "query/stream_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using lanecast::detail::Bvh;
using lanecast::detail::occupied_bytes;
using lanecast::detail::transpose8;

std::uint64_t naive_transpose(std::uint64_t x) {
    std::uint64_t out = 0;
    for (int r = 0; r < 8; ++r)
        for (int c = 0; c < 8; ++c)
            if ((x >> (8 * r + c)) & 1u) out |= std::uint64_t(1) << (8 * c + r);
    return out;
}

TEST(BitMatrix, TransposeMovesBitRowColumnToColumnRow) {
    EXPECT_EQ(transpose8(0), 0u);
    EXPECT_EQ(transpose8(~std::uint64_t(0)), ~std::uint64_t(0));
    EXPECT_EQ(transpose8(0x8040201008040201ull), 0x8040201008040201ull);  // the diagonal stays
    EXPECT_EQ(transpose8(0xFF), 0x0101010101010101ull);                   // row 0 becomes column 0
    for (int r = 0; r < 8; ++r)
        for (int c = 0; c < 8; ++c)
            EXPECT_EQ(transpose8(std::uint64_t(1) << (8 * r + c)), std::uint64_t(1) << (8 * c + r)) << r << ", " << c;
    std::mt19937_64 g(0xB175);
    for (int k = 0; k < 100000; ++k) {
        const std::uint64_t x = g() & g();  // sparse and dense rows alike
        ASSERT_EQ(transpose8(x), naive_transpose(x)) << std::hex << x;
    }
}

TEST(BitMatrix, OccupiedBytesFindsEveryNonZeroByte) {
    EXPECT_EQ(occupied_bytes(0), 0u);
    for (int b = 0; b < 64; ++b) EXPECT_EQ(occupied_bytes(std::uint64_t(1) << b), 1u << (b / 8)) << "bit " << b;
    std::mt19937_64 g(0x0CC);
    for (int k = 0; k < 100000; ++k) {
        std::uint64_t x = g();
        for (int c = 0; c < 8; ++c)
            if (g() & 1u) x &= ~(std::uint64_t(0xFF) << (8 * c));
        unsigned want = 0;
        for (int c = 0; c < 8; ++c)
            if ((x >> (8 * c)) & 0xFFu) want |= 1u << c;
        ASSERT_EQ(occupied_bytes(x), want) << std::hex << x;
    }
}

TEST(StreamOrder, SpreadPutsBitKAtBitThreeK) {
    for (std::uint32_t v = 0; v < 128; ++v) {
        std::uint32_t want = 0;
        for (int k = 0; k < 7; ++k) want |= ((v >> k) & 1u) << (3 * k);
        ASSERT_EQ(lanecast::detail::spread3(v), want) << v;
    }
}

TEST(StreamOrder, RadixSortOrdersByKeyAndKeepsTies) {
    std::mt19937_64 g(0x5027);
    for (const std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(1024), std::size_t(5000)}) {
        std::vector<std::uint64_t> v(n), tmp(n);
        for (std::size_t i = 0; i < n; ++i) v[i] = (g() % (i % 3 == 0 ? 16u : (1u << 30))) << 32 | i;  // many ties
        std::vector<std::uint64_t> want = v;
        std::stable_sort(want.begin(), want.end(), [](std::uint64_t a, std::uint64_t b) { return (a >> 32) < (b >> 32); });
        lanecast::detail::sort_by_key(v.data(), tmp.data(), n);
        ASSERT_EQ(v, want) << "n " << n;
    }
}

TEST(StreamOrder, KeysGroupByOctantThenOriginThenDirection) {
    const float o[3] = {0.1f, 0.2f, 0.3f}, far[3] = {9.0f, 0.2f, 0.3f};
    const float d[3] = {0.5f, 0.25f, -1.0f}, near_d[3] = {0.51f, 0.25f, -1.0f}, flip[3] = {-0.5f, 0.25f, -1.0f};
    const std::uint32_t k = lanecast::detail::ray_order_key(o, d, 1.0f);
    EXPECT_EQ(k >> 27, 4u);                                                    // dz < 0
    EXPECT_EQ(k >> 21, lanecast::detail::ray_order_key(o, near_d, 1.0f) >> 21);  // same octant and cell
    EXPECT_NE(k >> 27, lanecast::detail::ray_order_key(o, flip, 1.0f) >> 27);    // another octant
    EXPECT_NE(k >> 21, lanecast::detail::ray_order_key(far, d, 1.0f) >> 21);     // another origin cell
    const float zero[3] = {0.0f, 0.0f, 0.0f}, nan[3] = {NAN, 0.0f, 1.0f}, nan_y[3] = {1.0f, NAN, 0.0f};
    EXPECT_EQ(lanecast::detail::ray_order_key(o, nan_y, 1.0f), 0x3FFFFFFFu);  // std::max drops this NaN
    EXPECT_EQ(lanecast::detail::ray_order_key(o, nan, 1.0f), 0x3FFFFFFFu);
    EXPECT_EQ(lanecast::detail::ray_order_key(o, zero, 1.0f), 0x3FFFFFFFu);
    EXPECT_EQ(lanecast::detail::ray_order_key(nan, d, 1.0f), 0x3FFFFFFFu);
    EXPECT_EQ(lanecast::detail::ray_order_key(o, d, INFINITY) >> 30, 0u);  // a tiny extent stays a key
    const float tiny[3] = {1e-37f, 0.0f, -0.0f};  // 127.99 / max|d| would overflow
    EXPECT_EQ(lanecast::detail::ray_order_key(o, tiny, 1.0f) & 0x1FFFFFu, lanecast::detail::spread3(127));
}

// query_box_ray's double pad, (8u + 64u)·reach [+ 64u·reach²/r_min], in long double (64-bit
// mantissa: these few operations are exact to far below float's ulp).
long double double_pad(const float o[3], double extent, double min_radius, bool textbook) {
    const long double u = 0x1p-24L;
    const long double reach = std::fabs((long double)o[0]) + std::fabs((long double)o[1]) + std::fabs((long double)o[2]) + extent;
    long double pad = 72 * u * reach;
    if (textbook) pad += 64 * u * reach * (reach / min_radius);
    return pad;
}

TEST(FloatPad, ShiftedOriginsLieAtLeastTheDoublePadAway) {
    std::mt19937_64 g(0xF1A7);
    std::uniform_real_distribution<double> unit(-1, 1);
    std::uniform_int_distribution<int> e_origin(-30, 30), e_scene(-20, 20), e_radius(-12, 0);
    const std::uint64_t seed = 0xF1A7;
    for (int k = 0; k < 200000; ++k) {
        Bvh bvh;
        bvh.extent = std::ldexp(std::fabs(unit(g)) + 0.01, e_scene(g));
        bvh.min_radius = bvh.extent * std::ldexp(std::fabs(unit(g)) + 0.01, e_radius(g));
        lanecast::detail::set_float_pad_terms(bvh);
        const int eo = e_origin(g);
        const float o[3] = {float(std::ldexp(unit(g), eo)), float(std::ldexp(unit(g), eo)),
                            k % 7 == 0 ? 0.0f : float(std::ldexp(unit(g), eo - 3))};
        for (const bool textbook : {false, true}) {
            const float a[3] = {std::fabs(o[0]), std::fabs(o[1]), std::fabs(o[2])};
            const float pad = textbook ? lanecast::detail::float_box_pad<lanecast::detail::kTextbook>(bvh, a[0], a[1], a[2])
                                       : lanecast::detail::float_box_pad<0u>(bvh, a[0], a[1], a[2]);
            const long double want = double_pad(o, bvh.extent, bvh.min_radius, textbook);
            ASSERT_GE((long double)pad, want) << "seed " << seed << " case " << k << " textbook " << textbook;
            for (int ax = 0; ax < 3; ++ax) {
                const float grown = lanecast::detail::float_grown(a[ax], pad);
                const float lo = o[ax] + grown, hi = o[ax] - grown;
                ASSERT_GE((long double)lo - o[ax], want) << "seed " << seed << " case " << k << " axis " << ax;
                ASSERT_GE(o[ax] - (long double)hi, want) << "seed " << seed << " case " << k << " axis " << ax;
            }
        }
    }
}

}  // namespace
