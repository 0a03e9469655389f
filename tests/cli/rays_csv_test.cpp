// Ray files in, hit files out: accepted syntax, exact error messages, exact number output.
#include <scenefile/rays_csv.hpp>
#include <scenefile/random_scene.hpp>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

namespace {

using namespace lanecast::scenefile;
using lanecast::Hit;
using lanecast::Ray;

TEST(RaysCsv, ParsesNumbersCommentsAndBlankLines) {
    const auto rays = parse_rays_csv("# header\n\n0,0,100,0,0,-1\r\n  1.5 , -2e3,+3, nan,inf,-inf\n   \n# end", "r.csv");
    ASSERT_TRUE(rays) << rays.error();
    ASSERT_EQ(rays->size(), 2u);
    const Ray<double>& a = (*rays)[0];
    EXPECT_EQ(a.oz, 100.0);
    EXPECT_EQ(a.dz, -1.0);
    const Ray<double>& b = (*rays)[1];
    EXPECT_EQ(b.ox, 1.5);
    EXPECT_EQ(b.oy, -2000.0);
    EXPECT_EQ(b.oz, 3.0);
    EXPECT_TRUE(std::isnan(b.dx));
    EXPECT_EQ(b.dy, std::numeric_limits<double>::infinity());
    EXPECT_EQ(b.dz, -std::numeric_limits<double>::infinity());
}

TEST(RaysCsv, EmptyFileHasNoRays) {
    const auto rays = parse_rays_csv("", "r.csv");
    ASSERT_TRUE(rays);
    EXPECT_TRUE(rays->empty());
}

struct BadCsv {
    const char* text;
    const char* message;
};

class RaysCsvError : public ::testing::TestWithParam<BadCsv> {};

TEST_P(RaysCsvError, ExactMessage) {
    const auto rays = parse_rays_csv(GetParam().text, "r.csv");
    ASSERT_FALSE(rays) << GetParam().text;
    EXPECT_EQ(rays.error(), GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(Messages, RaysCsvError, ::testing::Values(
    BadCsv{"0,0,0,0,0,1\n# c\n0,0,0,0,1\n", "r.csv: line 3: expected 6 comma-separated numbers, got 5"},
    BadCsv{"0,0,0,0,0,1,2\n", "r.csv: line 1: expected 6 comma-separated numbers, got 7"},
    BadCsv{"\n0,0,abc,0,0,1\n", "r.csv: line 2: field 3: not a number: \"abc\""},
    BadCsv{"0,,0,0,0,1\n", "r.csv: line 1: field 2: not a number: \"\""},
    BadCsv{"0,0,0,0,0,1.0x\n", "r.csv: line 1: field 6: not a number: \"1.0x\""},
    BadCsv{"0x10,0,0,0,0,1\n", "r.csv: line 1: field 1: not a number: \"0x10\""},
    BadCsv{"1 2,0,0,0,0,1\n", "r.csv: line 1: field 1: not a number: \"1 2\""},
    BadCsv{"+-1,0,0,0,0,1\n", "r.csv: line 1: field 1: not a number: \"+-1\""},
    BadCsv{"0,0,0,1e400,0,1\n", "r.csv: line 1: field 4: out of range: \"1e400\""}));

TEST(RaysCsv, MissingFileIsNamed) {
    const auto rays = load_rays_csv("/nonexistent-dir/rays.csv");
    ASSERT_FALSE(rays);
    EXPECT_EQ(rays.error(), "/nonexistent-dir/rays.csv: cannot open: No such file or directory");
}

TEST(RaysCsv, ToFloatRoundsToNearestAndOverflowsToInf) {
    // 0x1.ffffffp127 is the midpoint above FLT_MAX (ties to even: inf); just below it, FLT_MAX.
    const std::vector<Ray<double>> in = {{0.1, 1e300, -1e300, std::nan(""), 0x1.ffffffp127, -0x1.fffffefp127}};
    const auto out = to_float(in);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].ox, 0.1f);
    EXPECT_EQ(out[0].oy, std::numeric_limits<float>::infinity());
    EXPECT_EQ(out[0].oz, -std::numeric_limits<float>::infinity());
    EXPECT_TRUE(std::isnan(out[0].dx));
    EXPECT_EQ(out[0].dy, std::numeric_limits<float>::infinity());
    EXPECT_EQ(out[0].dz, -FLT_MAX);
}

TEST(HitsCsv, ExactFormat) {
    const std::vector<Hit<float>> f = {{15.0f, 0}, {0.1f, 2}, {}};
    EXPECT_EQ(format_hits(std::span<const Hit<float>>(f)), "0,15\n2,0.10000000149011612\n-1,inf\n");
    const std::vector<Hit<double>> d = {{0.1, 7}, {1e-300, 2147483647}};
    EXPECT_EQ(format_hits(std::span<const Hit<double>>(d)), "7,0.10000000000000001\n2147483647,1e-300\n");
    const std::vector<std::int32_t> ids = {-1, 3};
    const std::vector<double> t = {std::numeric_limits<double>::infinity(), 2.5};
    EXPECT_EQ(format_hits(ids, t), "-1,inf\n3,2.5\n");
}

/// %.17g is exact: parsing the printed t gives back the same double.
TEST(HitsCsv, SeventeenDigitsRoundTrip) {
    const std::uint64_t seed = 20240611;
    SplitMix64 rng(seed);
    for (int i = 0; i < 10000; ++i) {
        const double t = std::ldexp(rng.uniform(1.0, 2.0), int(rng.next() % 200) - 100);
        std::string line;
        append_hit_line(line, 1, t);
        const double back = std::strtod(line.c_str() + 2, nullptr);
        ASSERT_EQ(back, t) << "seed " << seed << " draw " << i << " line " << line;
    }
}

}  // namespace
