// `lanecast cast`: exact answers for rays whose hits are representable, in both precisions.
#include "cli_run.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::read_file;

// fig3-18: one sphere, centre 0, radius 85.
const char* const kRays =
    "# ox,oy,oz,dx,dy,dz\n"
    "0,0,100,0,0,-1\n"      // straight down the axis: t = 100 - 85
    "\n"
    "0,0,0,1,0,0\n"         // from the centre: the far side, t = 85
    "0,0,100,0,0,-2\n"      // unnormalized direction: t = 15 / 2
    "200,0,100,0,0,-1\n"    // outside the disk: miss
    "nan,0,100,0,0,-1\n"    // NaN origin: miss
    "0,0,100,0,0,0\n"       // zero direction: miss
    "0,0,100,inf,0,-1\n"    // infinite direction: miss
    "0,85,100,0,0,-1\n";    // tangent: discriminant exactly 0, t = 100
const char* const kHits = "0,15\n0,85\n0,7.5\n-1,inf\n-1,inf\n-1,inf\n-1,inf\n0,100\n";

TEST_F(CliTest, CastExactHitsBothPrecisionsAndFormulations) {
    dir.write("rays.csv", kRays);
    for (const char* precision : {"float", "double"}) {
        for (const char* quadratic : {"stable", "textbook"}) {
            SCOPED_TRACE(std::string(precision) + " " + quadratic);
            const auto r = run(std::string("cast --scene fig3-18-red-sphere --rays rays.csv --precision ") +
                               precision + " --quadratic " + quadratic);
            ASSERT_EQ(r.status, 0) << r.err;
            EXPECT_EQ(r.out, kHits);
            EXPECT_EQ(r.err, "");
        }
    }
}

TEST_F(CliTest, CastToFileEqualsStdout) {
    dir.write("rays.csv", kRays);
    const auto r = run("cast --scene fig3-18-red-sphere --rays rays.csv -o hits.csv");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(read_file(dir.file("hits.csv")), kHits);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"hits.csv", "rays.csv"}));
}

TEST_F(CliTest, CastSceneFileWithPlane) {
    dir.write("scene.json", R"({"objects": [
        {"type": "sphere", "center": [0, -25, 0], "radius": 80.0, "color": [1, 0, 0]},
        {"type": "sphere", "center": [0, 30, 0], "radius": 60.0, "color": [1, 1, 0]},
        {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 1], "color": [0.0, 0.3, 0.0]}]})");
    // Ray 1: plane t = ((0,95,-100)·n)/(d·n) = 5, nearer than sphere 0 (t ≈ 61).
    // Ray 2: along +y at z = 100, above both spheres; the plane is behind it (t = -5): miss.
    // Ray 3: plane t = 200 n_z / (2 n_z) = 100; both spheres are passed at distances > r.
    // The normalized normal is rounded, so plane t is within a few ulp of the exact value.
    dir.write("rays.csv", "0,-95,100,0,0,-1\n0,-95,100,0,1,0\n0,0,-200,0,1,1\n");
    for (const char* precision : {"float", "double"}) {
        SCOPED_TRACE(precision);
        const auto r = run(std::string("cast --scene scene.json --rays rays.csv --precision ") + precision);
        ASSERT_EQ(r.status, 0) << r.err;
        const auto hits = lines(r.out);
        ASSERT_EQ(hits.size(), 3u);
        ASSERT_EQ(hits[0].substr(0, 2), "2,");
        EXPECT_NEAR(std::strtod(hits[0].c_str() + 2, nullptr), 5.0, 1e-5);
        EXPECT_EQ(hits[1], "-1,inf");
        ASSERT_EQ(hits[2].substr(0, 2), "2,");
        EXPECT_NEAR(std::strtod(hits[2].c_str() + 2, nullptr), 100.0, 1e-4);
    }
}

/// Partial packets: 8k + 5 rays still give one line per ray, in order.
TEST_F(CliTest, CastManyRaysOneLineEach) {
    std::string rays, expected;
    for (int i = 0; i < 8 * 20 + 5; ++i) {
        const bool hit = i % 3 != 0;
        rays += std::to_string(hit ? 0 : 300) + ",0,100,0,0,-1\n";
        expected += hit ? "0,15\n" : "-1,inf\n";
    }
    dir.write("rays.csv", rays);
    const auto r = run("cast --scene fig3-18-red-sphere --rays rays.csv");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, expected);
}

TEST_F(CliTest, CastEmptyRaysFileGivesEmptyOutput) {
    dir.write("rays.csv", "# nothing\n");
    const auto r = run("cast --scene fig3-18-red-sphere --rays rays.csv -o hits.csv");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read_file(dir.file("hits.csv")), "");
}

}  // namespace
