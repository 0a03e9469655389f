// Progress on stderr (docs/design.md §11): lines with --progress, none without it when stderr is
// not a terminal (as here), none with --quiet; for cast (rays) and render (pixels, every render
// of --repeat counted). No timing is asserted: only the lines' form and the counts.
#include "cli_run.hpp"
#include "npy_bytes.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::csv_text;
using lanecast::testing::npy_file;
using lanecast::testing::npy_floats;
using lanecast::testing::random_rays;
using lanecast::testing::rays_dict;

class CliProgress : public CliTest {
protected:
    void SetUp() override {
        const auto rays = random_rays(kRays, 6, 7);
        dir.write("rays.csv", csv_text(rays, 6));
        dir.write("rays.npy", npy_file(rays_dict("<f8", kRays, 6), npy_floats(rays, false)));
    }
    static constexpr std::size_t kRays = 20000;
};

TEST_F(CliProgress, LinesWithTheFlag) {
    for (const char* rays : {"rays.csv", "rays.npy", "- < rays.csv"}) {
        SCOPED_TRACE(rays);
        const auto r = run(std::string("cast --scene chapter3-opener -o hits.csv --progress --rays ") + rays);
        ASSERT_EQ(r.status, 0) << r.err;
        ASSERT_FALSE(r.err.empty());
        EXPECT_EQ(r.err.back(), '\n');
        const auto got = lines(r.err);
        // Lines before the last (if the run took long enough): rays done, rate, and time left when
        // the input's size is known.
        const std::regex during("lanecast cast: [0-9]+ rays( \\([0-9]+%\\))?, [0-9.e+-]+ Mrays/s(, [0-9.]+ s left)?");
        for (std::size_t i = 0; i + 1 < got.size(); ++i) EXPECT_TRUE(std::regex_match(got[i], during)) << got[i];
        EXPECT_TRUE(std::regex_match(got.back(), std::regex("lanecast cast: 20000 rays in [0-9.]+ s, [0-9.e+-]+ Mrays/s")))
            << got.back();
        EXPECT_EQ(lines(lanecast::testing::read_file(dir.file("hits.csv"))).size(), kRays);
    }
}

TEST_F(CliProgress, NoneWithoutTheFlagOffATerminalNorWithQuiet) {
    for (const char* flags : {"", "--quiet", "--progress --quiet"}) {
        SCOPED_TRACE(flags);
        const auto r = run(std::string("cast --scene chapter3-opener --rays rays.npy -o hits.npy ") + flags);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "");
    }
}

TEST_F(CliProgress, RenderCountsEveryPixelOfEveryRender) {
    // 123 × 45 pixels, three renders: the closing line counts them all, on both hit passes'
    // entries (the image alone, and with --hits the frame).
    for (const char* hits : {"", "--hits hits.csv"}) {
        SCOPED_TRACE(hits);
        const auto r = run(std::string("render --scene chapter3-opener --hres 123 --vres 45 --repeat 3 -o p.png --progress ") + hits);
        ASSERT_EQ(r.status, 0) << r.err;
        const auto got = lines(r.err);
        ASSERT_FALSE(got.empty());
        const std::regex during("lanecast render: [0-9]+ rays \\([0-9]+%\\), [0-9.e+-]+ Mrays/s, [0-9.]+ s left");
        for (std::size_t i = 0; i + 1 < got.size(); ++i) EXPECT_TRUE(std::regex_match(got[i], during)) << got[i];
        EXPECT_TRUE(std::regex_match(got.back(), std::regex("lanecast render: 16605 rays in [0-9.]+ s, [0-9.e+-]+ Mrays/s")))
            << got.back();
    }
    for (const char* flags : {"", "--quiet", "--progress --quiet"}) {
        SCOPED_TRACE(flags);
        const auto r = run(std::string("render --scene chapter3-opener --hres 50 --vres 40 -o p.png ") + flags);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "");
    }
}

}  // namespace
