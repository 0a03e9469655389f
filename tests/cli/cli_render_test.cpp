// `lanecast render` and `lanecast scenes`, run as a user would.
#include "cli_run.hpp"
#include "png_read.hpp"

#include <lanecast/lanecast.hpp>
#include <lanecast/scenefile/builtin_scenes.hpp>
#include <lanecast/scenefile/scene_file.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <regex>

namespace {

using lanecast::testing::CliTest;
using lanecast::testing::png_header_size;
using lanecast::testing::read_file;
using lanecast::testing::read_png;
using Size = std::pair<long, long>;

// The image the library renders for built-in `name` (rows top to bottom, as in the PNG).
std::vector<std::uint8_t> library_image(const std::string& name, lanecast::Precision p,
                                        lanecast::Tracer tracer = lanecast::Tracer::colour,
                                        lanecast::ToneMap tone = lanecast::ToneMap::max_to_one) {
    auto desc = lanecast::scenefile::load_builtin(name);
    EXPECT_TRUE(desc.has_value()) << desc.error();
    auto scene = lanecast::scenefile::build_scene(*desc);
    EXPECT_TRUE(scene.has_value()) << scene.error();
    lanecast::RenderOptions opt;
    opt.precision = p;
    opt.tracer = tracer;
    lanecast::Image8 image;
    EXPECT_EQ(lanecast::render_image(image, *scene, desc->view, opt, tone), lanecast::Status::ok);
    return image.rgb;
}

TEST_F(CliTest, RenderWithoutArgumentsMakesTheChapterOpener) {
    const auto r = run("render");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(std::regex_match(r.out, std::regex("chapter3-opener: 400x400, float, 160000 rays in [0-9.]+ ms \\(1 render\\), "
                                                   "[0-9.]+ Mrays/s; [0-9.]+ ms in all -> chapter3-opener\\.png\n")))
        << r.out;
    EXPECT_EQ(png_header_size(read_file(dir.file("chapter3-opener.png"))), (Size{400, 400}));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"chapter3-opener.png"});
}

TEST_F(CliTest, RenderEachFigure) {
    const std::vector<std::pair<std::string, long>> figures = {
        {"chapter3-opener", 400}, {"fig3-18-red-sphere", 200}, {"fig3-20-two-spheres-plane", 200},
        {"fig3-21-two-spheres-plane-300", 300}, {"random-1000", 400}};
    for (const auto& [name, size] : figures) {
        for (const char* precision : {"float", "double"}) {
            SCOPED_TRACE(name + " " + precision);
            const auto r = run("render --scene " + name + " --precision " + precision);
            ASSERT_EQ(r.status, 0) << r.err;
            const auto png = read_png(dir.file(name + ".png"));
            ASSERT_TRUE(png.ok);
            EXPECT_EQ(png.width, size);
            EXPECT_EQ(png.height, size);
            // Byte for byte the library's render of the same scene and precision (whose pixels
            // the kernel suites check against scalar_ref).
            EXPECT_TRUE(png.rgb == library_image(name, std::string(precision) == "float" ? lanecast::Precision::f32
                                                                                         : lanecast::Precision::f64))
                << "the PNG is not the library's image";
        }
    }
}

TEST_F(CliTest, RedSphereColoursAndHits) {
    const auto r = run("render --scene fig3-18-red-sphere --precision double -o red.png --hits hits.csv");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto png = read_png(dir.file("red.png"));
    ASSERT_TRUE(png.ok);
    EXPECT_EQ(png.pixel(100, 99), (std::vector<int>{255, 0, 0}));  // pixel (r 100, c 100): x = y = 0.5
    EXPECT_EQ(png.pixel(0, 0), (std::vector<int>{0, 0, 0}));
    const auto hits = lines(read_file(dir.file("hits.csv")));
    ASSERT_EQ(hits.size(), 200u * 200u);
    EXPECT_EQ(hits[0], "-1,inf");  // bottom-left corner, x = y = -99.5
    const std::string centre = hits[100 * 200 + 100];
    ASSERT_EQ(centre.substr(0, 2), "0,");
    EXPECT_NEAR(std::strtod(centre.c_str() + 2, nullptr), 100 - std::sqrt(7224.5), 1e-12);
}

TEST_F(CliTest, HitsHaveOneLinePerPixelWithOverrides) {
    const auto r = run("render --scene fig3-20-two-spheres-plane --hres 31 --vres 17 --pixel-size 3 --hits h.csv");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("31x17"), std::string::npos) << r.out;
    EXPECT_EQ(lines(read_file(dir.file("h.csv"))).size(), 31u * 17u);
    EXPECT_EQ(png_header_size(read_file(dir.file("fig3-20-two-spheres-plane.png"))), (Size{31, 17}));
}

/// docs/design.md §10: binning must not change any answer.
TEST_F(CliTest, BinningGivesIdenticalHits) {
    for (const char* precision : {"float", "double"}) {
        SCOPED_TRACE(precision);
        const std::string common = std::string("render --scene random-1000 --precision ") + precision;
        ASSERT_EQ(run(common + " --hits binned.csv").status, 0);
        ASSERT_EQ(run(common + " --no-binning --hits plain.csv").status, 0);
        const std::string binned = read_file(dir.file("binned.csv"));
        EXPECT_EQ(lines(binned).size(), 160000u);
        EXPECT_TRUE(binned == read_file(dir.file("plain.csv")));
    }
}

TEST_F(CliTest, EveryTracerAndToneMapRuns) {
    const std::pair<const char*, lanecast::Tracer> tracers[] = {{"colour", lanecast::Tracer::colour},
                                                                {"depth", lanecast::Tracer::depth},
                                                                {"normal", lanecast::Tracer::normal},
                                                                {"id", lanecast::Tracer::id}};
    const std::pair<const char*, lanecast::ToneMap> tones[] = {{"max-to-one", lanecast::ToneMap::max_to_one},
                                                               {"clamp", lanecast::ToneMap::clamp_to_colour}};
    std::vector<std::vector<std::uint8_t>> seen;
    for (const auto& [tracer, tracer_value] : tracers) {
        for (const auto& [tone, tone_value] : tones) {
            SCOPED_TRACE(std::string(tracer) + " " + tone);
            const auto r = run(std::string("render --scene fig3-20-two-spheres-plane -o t.png --threads 2 --tracer ") +
                               tracer + " --tone " + tone);
            ASSERT_EQ(r.status, 0) << r.err;
            const auto png = read_png(dir.file("t.png"));
            ASSERT_TRUE(png.ok);
            EXPECT_TRUE(png.rgb == library_image("fig3-20-two-spheres-plane", lanecast::Precision::f32, tracer_value,
                                                 tone_value))
                << "the PNG is not the library's image for this tracer and tone map";
            if (std::string(tone) == "max-to-one") seen.push_back(png.rgb);
        }
    }
    for (std::size_t a = 0; a < seen.size(); ++a)
        for (std::size_t b = a + 1; b < seen.size(); ++b) EXPECT_FALSE(seen[a] == seen[b]) << "tracers " << a << ", " << b;
}

TEST_F(CliTest, ScenesListsEveryBuiltin) {
    const auto r = run("scenes");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto list = lines(r.out);
    const std::vector<std::string> names = {"chapter3-opener", "fig3-18-red-sphere", "fig3-20-two-spheres-plane",
                                            "fig3-21-two-spheres-plane-300", "random-1000", "random-100000",
                                            "chapter3-opener-pinhole", "random-100000-pinhole"};
    const std::vector<std::string> counts = {" 35 objects", " 1 objects", " 3 objects", " 3 objects",
                                             " 1000 objects", " 100000 objects", " 35 objects", " 100000 objects"};
    ASSERT_EQ(list.size(), names.size()) << r.out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        EXPECT_EQ(list[i].rfind(names[i] + " ", 0), 0u) << list[i];
        EXPECT_NE(list[i].find(counts[i]), std::string::npos) << list[i];
    }
    EXPECT_NE(list[0].find("400x400"), std::string::npos) << list[0];
}

}  // namespace
