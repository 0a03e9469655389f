// Ray files in, hit files out: accepted syntax, exact error messages, exact number output.
#include <lanecast/scenefile/rays_csv.hpp>
#include <lanecast/scenefile/random_scene.hpp>

#include <gtest/gtest.h>

#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <limits>
#include <ostream>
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

// Stable test names and listings (no pointer bytes): the case number and the message's words.
std::string csv_case_name(const ::testing::TestParamInfo<BadCsv>& info) {
    std::string name = "case" + std::to_string(info.index) + "_";
    for (const char* c = info.param.message; *c != '\0' && name.size() < 56; ++c)
        if (std::isalnum(static_cast<unsigned char>(*c))) name += *c;
        else if (name.back() != '_') name += '_';
    return name;
}

void PrintTo(const BadCsv& c, std::ostream* os) { *os << c.message; }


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
    BadCsv{"0,0,0,1e400,0,1\n", "r.csv: line 1: field 4: out of range: \"1e400\""}),
    csv_case_name);

TEST(RayLines, EightColumnsAndFirstRayColumns) {
    const std::string text = "# c\n\n 1,2,3,4,5,6,0.5,inf\n7,8,9,10,11,12,-1,2e3\n";
    EXPECT_EQ(first_ray_columns(text), 8u);
    EXPECT_EQ(first_ray_columns("# only\n\n"), 0u);
    EXPECT_EQ(first_ray_columns("1,2,3"), 3u);
    std::vector<double> rows;
    ASSERT_FALSE(parse_ray_lines(text, 8, rows));
    ASSERT_EQ(rows.size(), 16u);
    EXPECT_EQ(rows[6], 0.5);
    EXPECT_EQ(rows[7], std::numeric_limits<double>::infinity());
    EXPECT_EQ(rows[14], -1.0);
    EXPECT_EQ(rows[15], 2000.0);
}

TEST(RayLines, ErrorsCountLinesFromTheTextStartAndKeepEarlierRows) {
    std::vector<double> rows;
    const auto err = parse_ray_lines("1,2,3,4,5,6,7,8\n# x\n1,2,3,4,5,6\n", 8, rows);
    ASSERT_TRUE(err);
    EXPECT_EQ(err->line, 3u);
    EXPECT_EQ(err->message, "expected 8 comma-separated numbers, got 6");
    EXPECT_EQ(rows.size(), 8u);
    const auto bad = parse_ray_lines("1,2,3,4,5,6,7,x8\n", 8, rows);
    ASSERT_TRUE(bad);
    EXPECT_EQ(bad->message, "field 8: not a number: \"x8\"");
}

/// The plain-decimal fast path and std::from_chars give the same double for every form:
/// few and many digits, 17 significant digits, exponents, more than 19 digits, leading zeros.
TEST(RayLines, EveryNumberFormParsesExactly) {
    const std::uint64_t seed = 99;
    SplitMix64 rng(seed);
    const char* formats[] = {"%.0f", "%.3f", "%.7f", "%.17g", "%.9g", "%g", "%.25f", "%.22f", "%.30e", "%.2e"};
    for (int i = 0; i < 20000; ++i) {
        const double v = std::ldexp(rng.uniform(-1.0, 1.0), int(rng.next() % 80) - 40);
        const char* format = formats[rng.next() % (sizeof formats / sizeof *formats)];
        char field[96];
        std::snprintf(field, sizeof field, format, v);
        const std::string line = std::string(field) + ",0,0,0,0,1\n";
        std::vector<double> rows;
        ASSERT_FALSE(parse_ray_lines(line, 6, rows)) << field;
        ASSERT_EQ(rows[0], std::strtod(field, nullptr)) << "seed " << seed << " draw " << i << " field " << field;
    }
}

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
    EXPECT_EQ(format_hits(std::span<const Hit<double>>(d)), "7,0.1\n2147483647,1e-300\n");
    const std::vector<std::int32_t> ids = {-1, 3};
    const std::vector<double> t = {std::numeric_limits<double>::infinity(), 2.5};
    EXPECT_EQ(format_hits(ids, t), "-1,inf\n3,2.5\n");
}

/// The shortest round-trip form is exact: parsing the printed t gives back the same double,
/// the value %.17g printed before.
TEST(HitsCsv, ShortestFormRoundTripsLikeSeventeenDigits) {
    const std::uint64_t seed = 20240611;
    SplitMix64 rng(seed);
    for (int i = 0; i < 10000; ++i) {
        const double t = std::ldexp(rng.uniform(1.0, 2.0), int(rng.next() % 200) - 100);
        std::string line;
        append_hit_line(line, 1, t);
        const double back = std::strtod(line.c_str() + 2, nullptr);
        ASSERT_EQ(back, t) << "seed " << seed << " draw " << i << " line " << line;
        char g17[40];
        std::snprintf(g17, sizeof g17, "%.17g", t);
        ASSERT_EQ(std::strtod(g17, nullptr), back) << "seed " << seed << " draw " << i;
        ASSERT_LE(line.size(), 2 + std::string(g17).size() + 1) << line;
        const float f = static_cast<float>(t);
        std::string fline;
        append_hit_line(fline, 1, static_cast<double>(f));
        ASSERT_EQ(std::strtof(fline.c_str() + 2, nullptr), f) << "seed " << seed << " draw " << i << " " << fline;
        ASSERT_EQ(std::strtod(fline.c_str() + 2, nullptr), static_cast<double>(f)) << fline;
    }
}

}  // namespace
