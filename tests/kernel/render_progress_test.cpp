// RenderOptions::progress (kernel/include/lanecast/render.hpp): every hit pass adds exactly the
// frame's pixels — binned and unbinned orthographic tiles, the textbook orthographic rows,
// binned pinhole tiles, the textbook pinhole packet rows, the culled regions of a BVH scene —
// for both entries (render_into, render_image), on 1 and 3 threads, sizes that cut the last
// tile row, tile column and region; a second render adds as much again.
#include <lanecast/lanecast.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <string>

namespace lctest {
namespace {

lanecast::Scene cloud(lanecast::Accel accel, lanecast::Quadratic q) {
    lanecast::SceneBuilder b;
    b.accel(accel).quadratic(q);
    for (int i = 0; i < 2000; ++i)
        b.add(lanecast::SphereDesc{{double(i % 13) * 11 - 60, double(i % 7) * 15 - 45, -double(i % 17) * 9},
                                   2.0 + double(i % 5), {1, 1, 1}});
    auto s = b.build();
    EXPECT_TRUE(s.has_value()) << s.error();
    return std::move(s).value();
}

TEST(RenderProgress, EveryHitPassCountsEachPixelOnce) {
    lanecast::ViewPlane vp;
    vp.hres = 203, vp.vres = 131;  // not a multiple of a tile, a tile row or a region
    lanecast::Camera pinhole{lanecast::Projection::pinhole, {.eye = {0, 0, 150}, .look_at = {0, 0, 0}, .distance = 100}};
    struct Case {
        const char* name;
        lanecast::Accel accel;
        lanecast::Quadratic q;
        bool binning, pin;
    };
    const Case cases[] = {
        {"orthographic binned", lanecast::Accel::none, lanecast::Quadratic::stable, true, false},
        {"orthographic unbinned", lanecast::Accel::none, lanecast::Quadratic::stable, false, false},
        {"orthographic textbook rows", lanecast::Accel::none, lanecast::Quadratic::textbook, true, false},
        {"pinhole binned", lanecast::Accel::none, lanecast::Quadratic::stable, true, true},
        {"pinhole textbook packets", lanecast::Accel::none, lanecast::Quadratic::textbook, true, true},
        {"orthographic culled", lanecast::Accel::bvh, lanecast::Quadratic::stable, true, false},
        {"pinhole culled", lanecast::Accel::bvh, lanecast::Quadratic::stable, true, true},
    };
    const std::uint64_t pixels = std::uint64_t(vp.hres) * std::uint64_t(vp.vres);
    for (const Case& c : cases) {
        const lanecast::Scene scene = cloud(c.accel, c.q);
        for (const int threads : {1, 3}) {
            std::atomic<std::uint64_t> done{0};
            lanecast::RenderOptions o;
            o.threads = threads, o.binning = c.binning, o.progress = &done;
            if (c.pin) o.camera = pinhole;
            lanecast::RenderStats stats;
            o.stats = &stats;
            const std::string at = std::string(c.name) + ", " + std::to_string(threads) + " threads";
            lanecast::Frame frame;
            ASSERT_EQ(lanecast::render_into(frame, scene, vp, o), lanecast::Status::ok) << at;
            EXPECT_EQ(done.load(), pixels) << at << " (render_into)";
            lanecast::Image8 image;
            ASSERT_EQ(lanecast::render_image(image, scene, vp, o), lanecast::Status::ok) << at;
            EXPECT_EQ(done.load(), 2 * pixels) << at << " (render_image after render_into)";
            // The culled cases must have taken the culled pass (it alone visits nodes).
            EXPECT_EQ(stats.nodes_visited > 0, c.accel == lanecast::Accel::bvh) << at;
        }
    }
}

}  // namespace
}  // namespace lctest
