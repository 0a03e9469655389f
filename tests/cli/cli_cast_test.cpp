// `lanecast cast`: exact answers for rays whose hits are representable, in both precisions.
#include "cli_run.hpp"

#include <lanecast/lanecast.hpp>
#include <lanecast/scenefile/builtin_scenes.hpp>
#include <lanecast/scenefile/rays_csv.hpp>
#include <lanecast/scenefile/scene_file.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>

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

// Rays whose answers depend on the precision and the formulation: off-axis hits (t not a float)
// and far origins (textbook's b² − ac cancels in float). The tool must print what the library
// answers for the options given, and the four answers must differ, so that an ignored
// --precision or --quadratic fails.
const char* const kSensitiveRays =
    "0.1,0.2,100,0,0,-1\n"
    "30.3,-20.7,100,0,0,-1\n"
    "0,0.5,1e6,0,0,-1\n"
    "0.25,0,3e5,0,0.0001,-1\n";

template <class T>
std::string library_hits(const std::string& csv, lanecast::Quadratic q, lanecast::Isa isa = lanecast::Isa::best) {
    auto desc = lanecast::scenefile::load_builtin("fig3-18-red-sphere");
    EXPECT_TRUE(desc.has_value()) << desc.error();
    auto scene = lanecast::scenefile::build_scene(*desc, lanecast::Precisions::both, q, isa);
    EXPECT_TRUE(scene.has_value()) << scene.error();
    const auto rays = lanecast::scenefile::parse_rays_csv(csv, "rays.csv");
    EXPECT_TRUE(rays.has_value());
    std::vector<lanecast::Ray<T>> in;
    for (const auto& r : *rays) in.push_back({T(r.ox), T(r.oy), T(r.oz), T(r.dx), T(r.dy), T(r.dz)});
    std::vector<lanecast::Hit<T>> hits(in.size());
    EXPECT_EQ(scene->intersect(std::span<const lanecast::Ray<T>>(in), std::span<lanecast::Hit<T>>(hits)),
              lanecast::Status::ok);
    return lanecast::scenefile::format_hits(std::span<const lanecast::Hit<T>>(hits));
}

TEST_F(CliTest, CastHonoursPrecisionAndQuadratic) {
    dir.write("rays.csv", kSensitiveRays);
    std::set<std::string> outputs;
    for (const char* precision : {"float", "double"}) {
        for (const auto q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook}) {
            const std::string quadratic = q == lanecast::Quadratic::stable ? "stable" : "textbook";
            SCOPED_TRACE(std::string(precision) + " " + quadratic);
            const auto r = run(std::string("cast --scene fig3-18-red-sphere --rays rays.csv --precision ") + precision +
                               " --quadratic " + quadratic);
            ASSERT_EQ(r.status, 0) << r.err;
            EXPECT_EQ(r.out, std::string(precision) == "float" ? library_hits<float>(kSensitiveRays, q)
                                                               : library_hits<double>(kSensitiveRays, q));
            outputs.insert(r.out);
        }
    }
    EXPECT_EQ(outputs.size(), 4u) << "precision and formulation must each change these answers";
}

// --isa: every ISA this CPU runs gives the library's answers; an ISA it does not run is refused
// (exit 2, one line); an unknown name is refused by the option parser.
TEST_F(CliTest, CastIsaOption) {
    dir.write("rays.csv", kSensitiveRays);
    const std::vector<lanecast::Isa> supported = lanecast::supported_isas();
    for (const lanecast::Isa isa : {lanecast::Isa::sse4_2, lanecast::Isa::avx2, lanecast::Isa::avx512}) {
        const std::string name = lanecast::to_string(isa);
        SCOPED_TRACE(name);
        const auto r = run("cast --scene fig3-18-red-sphere --rays rays.csv --isa " + name);
        if (std::find(supported.begin(), supported.end(), isa) != supported.end()) {
            ASSERT_EQ(r.status, 0) << r.err;
            EXPECT_EQ(r.out, library_hits<float>(kSensitiveRays, lanecast::Quadratic::stable, isa));
        } else {
            EXPECT_EQ(r.status, 2);
            EXPECT_EQ(r.out, "");
            EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
        }
    }
    const auto bad = run("cast --scene fig3-18-red-sphere --rays rays.csv --isa avx9000");
    EXPECT_EQ(bad.status, 2);
    EXPECT_EQ(bad.out, "");
    EXPECT_NE(bad.err.find("--isa"), std::string::npos) << bad.err;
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
