// `cast` with 8-column rays (per-ray tmin, tmax) and `--query occluded` (docs/design.md §14).
#include "cli_run.hpp"
#include "npy_bytes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::csv_text;
using lanecast::testing::npy_file;
using lanecast::testing::npy_floats;
using lanecast::testing::npy_split;
using lanecast::testing::random_rays;
using lanecast::testing::rays_dict;
using lanecast::testing::read_file;

// fig3-18: sphere at the origin, radius 85. Down the axis from z = 100 the roots are 15 and 185.
const char* const kIntervalRays =
    "0,0,100,0,0,-1,0,10\n"          // 15 beyond tmax: miss
    "0,0,100,0,0,-1,0,15\n"          // tmax exactly the root: strict, miss
    "0,0,100,0,0,-1,15,200\n"        // tmin exactly the near root: strict, the far root 185
    "0,0,100,0,0,-1,0,inf\n"         // the usual interval: 15
    "0,0,100,0,0,-1,20,100\n"        // between the roots: miss
    "0,0,100,0,0,-1,50,50\n"         // tmin = tmax: miss
    "0,0,100,0,0,-1,100,20\n"        // tmin > tmax: miss
    "0,0,100,0,0,-1,nan,200\n"       // NaN bound: miss
    "0,0,100,0,0,-1,0,nan\n"         // NaN bound: miss
    "0,0,100,0,0,-1,-inf,1e300\n";   // huge interval: 15
const char* const kIntervalHits = "-1,inf\n-1,inf\n0,185\n0,15\n-1,inf\n-1,inf\n-1,inf\n-1,inf\n-1,inf\n0,15\n";
const char* const kIntervalOccluded = "0\n0\n1\n1\n0\n0\n0\n0\n0\n1\n";

TEST_F(CliTest, EightColumnIntervalsAreStrictBothPrecisions) {
    dir.write("rays.csv", kIntervalRays);
    for (const char* precision : {"float", "double"}) {
        SCOPED_TRACE(precision);
        const std::string cast = std::string("cast --scene fig3-18-red-sphere --rays rays.csv --precision ") + precision;
        const auto nearest = run(cast);
        ASSERT_EQ(nearest.status, 0) << nearest.err;
        EXPECT_EQ(nearest.out, kIntervalHits);
        const auto occluded = run(cast + " --query occluded");
        ASSERT_EQ(occluded.status, 0) << occluded.err;
        EXPECT_EQ(occluded.out, kIntervalOccluded);
    }
}

TEST_F(CliTest, SixColumnOcclusion) {
    dir.write("rays.csv", "0,0,100,0,0,-1\n300,0,100,0,0,-1\n# c\n0,0,0,1,0,0\nnan,0,0,1,0,0\n");
    const auto r = run("cast --scene fig3-18-red-sphere --rays rays.csv --query occluded");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "1\n0\n1\n0\n");
}

/// occluded(r) = (nearest(r).t < tmax) on every ray, in both formats and precisions.
TEST_F(CliTest, OccludedEqualsNearestWithinTmax) {
    const std::uint64_t seed = 777;
    const std::size_t count = 20000;
    const std::vector<double> rays = random_rays(count, 8, seed);
    dir.write("rays.csv", csv_text(rays, 8));
    for (const char* precision : {"float", "double"}) {
        SCOPED_TRACE(std::string(precision) + " seed " + std::to_string(seed));
        const std::string cast = std::string("cast --scene chapter3-opener --rays rays.csv --precision ") + precision;
        const auto nearest = run(cast);
        const auto occluded = run(cast + " --query occluded");
        ASSERT_EQ(nearest.status, 0) << nearest.err;
        ASSERT_EQ(occluded.status, 0) << occluded.err;
        const auto hits = lines(nearest.out);
        const auto occ = lines(occluded.out);
        ASSERT_EQ(hits.size(), count);
        ASSERT_EQ(occ.size(), count);
        std::size_t hit_count = 0;
        for (std::size_t i = 0; i < count; ++i) {
            const double t = std::strtod(hits[i].c_str() + hits[i].find(',') + 1, nullptr);
            const double tmax = rays[8 * i + 7];
            const bool expected = hits[i] != "-1,inf" && t < tmax;
            ASSERT_EQ(occ[i], expected ? "1" : "0") << "ray " << i << " nearest " << hits[i] << " tmax " << tmax;
            hit_count += expected ? 1 : 0;
        }
        // Both answers occur, so the comparison is not vacuous.
        EXPECT_GT(hit_count, count / 10);
        EXPECT_LT(hit_count, count);
    }
    // The npy form of the same rays gives the same answers.
    dir.write("rays.npy", npy_file(rays_dict("<f8", count, 8), npy_floats(rays, false)));
    const auto npy = run("cast --scene chapter3-opener --rays rays.npy --query occluded -o occ.npy");
    ASSERT_EQ(npy.status, 0) << npy.err;
    const auto parts = npy_split(read_file(dir.file("occ.npy")));
    ASSERT_TRUE(parts.ok);
    EXPECT_NE(parts.dict.find("'descr': '|u1'"), std::string::npos) << parts.dict;
    const auto csv = lines(run("cast --scene chapter3-opener --rays rays.csv --query occluded --precision double").out);
    ASSERT_EQ(parts.data.size(), count);
    for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(std::string(1, char('0' + parts.data[i])), csv[i]) << i;
}

TEST_F(CliTest, EightColumnNpyEqualsCsv) {
    const std::size_t count = 5000;
    const std::vector<double> rays = random_rays(count, 8, 4242);
    dir.write("rays.csv", csv_text(rays, 8));
    dir.write("rays.npy", npy_file(rays_dict("<f4", count, 8), npy_floats(rays, true)));
    const auto csv = run("cast --scene chapter3-opener --rays rays.csv");
    const auto npy = run("cast --scene chapter3-opener --rays rays.npy -o hits.npy");
    ASSERT_EQ(csv.status, 0) << csv.err;
    ASSERT_EQ(npy.status, 0) << npy.err;
    const auto parts = npy_split(read_file(dir.file("hits.npy")));
    ASSERT_TRUE(parts.ok);
    const auto expected = lines(csv.out);
    ASSERT_EQ(parts.data.size(), 8 * count);
    for (std::size_t i = 0; i < count; ++i) {
        std::int32_t id = 0;
        float t = 0;
        std::memcpy(&id, parts.data.data() + 8 * i, 4);
        std::memcpy(&t, parts.data.data() + 8 * i + 4, 4);
        const double want_t = std::strtod(expected[i].c_str() + expected[i].find(',') + 1, nullptr);
        ASSERT_EQ(id, std::atoi(expected[i].c_str())) << i;
        ASSERT_EQ(static_cast<double>(t), want_t) << i;
    }
}

}  // namespace
