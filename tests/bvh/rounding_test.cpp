// The outward rounding of doubles to float (kernel/src/common/rounding.hpp), an internal helper
// that the BVH boxes, the traversal's box-space bounds and the binned renders' early-exit keys
// rely on: float_below(x) is the largest float <= x, float_above(x) the smallest >= x. Tested
// directly, since the pads around its uses would hide an error of one ulp.
#include "common/rounding.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace {

using lanecast::detail::float_above;
using lanecast::detail::float_below;

// x is finite or infinite (not NaN). The largest float <= x, by the definition.
void expect_tight(double x) {
    const float lo = float_below(x), hi = float_above(x);
    EXPECT_LE(double(lo), x) << "x = " << x;
    EXPECT_GE(double(hi), x) << "x = " << x;
    if (lo != INFINITY) {
        EXPECT_GT(double(std::nextafter(lo, INFINITY)), x) << "float_below(" << x << ") is not the largest";
    }
    if (hi != -INFINITY) {
        EXPECT_LT(double(std::nextafter(hi, -INFINITY)), x) << "float_above(" << x << ") is not the smallest";
    }
}

TEST(Rounding, NamedCases) {
    constexpr double denorm = std::numeric_limits<float>::denorm_min();
    for (const double x : {0.0, -0.0, 1.0, -1.0, 0.1, -0.1, 1.0 / 3.0, denorm, -denorm, denorm / 2, -denorm / 2,
                           double(FLT_MIN), double(FLT_MAX), -double(FLT_MAX), double(FLT_MAX) * 1.5,
                           -double(FLT_MAX) * 1.5, 1e300, -1e300, double(INFINITY), -double(INFINITY)})
        expect_tight(x);
    EXPECT_EQ(float_below(1.0), 1.0f) << "exact values stay";
    EXPECT_EQ(float_above(-0.5), -0.5f);
    EXPECT_EQ(float_below(double(FLT_MAX) * 1.5), FLT_MAX);
    EXPECT_EQ(float_above(double(FLT_MAX) * 1.5), INFINITY);
    EXPECT_TRUE(std::isnan(float_below(std::nan(""))));
    EXPECT_TRUE(std::isnan(float_above(std::nan(""))));
}

// Doubles of every magnitude, both signs, seeded; each one's float neighbours must bracket it.
TEST(Rounding, RandomDoublesAreBracketedByNeighbours) {
    const std::uint64_t seed = 20261221;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> mant(-1.0, 1.0);
    std::uniform_int_distribution<int> expo(-160, 140);
    for (int i = 0; i < 200000; ++i) {
        const double x = std::ldexp(mant(rng), expo(rng));
        SCOPED_TRACE(testing::Message() << "seed " << seed << ", case " << i);
        expect_tight(x);
        if (HasFailure()) return;
    }
}

}  // namespace
