// render(), render_into() and render_image() refuse invalid view planes and options with a
// message (render) or Status::invalid_argument (render_into, render_image).
#include "nproc_limit.hpp"
#include "random_scene.hpp"
#include "sanitized.hpp"

#include <limits>

namespace lctest {
namespace {

constexpr double kViewNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kViewInf = std::numeric_limits<double>::infinity();

struct BadView {
    lanecast::ViewPlane vp;
    const char* message;
};

std::vector<BadView> bad_views() {
    std::vector<BadView> out;
    auto add = [&](auto edit, const char* message) {
        lanecast::ViewPlane vp;
        edit(vp);
        out.push_back({vp, message});
    };
    const char* res = "view_plane: hres and vres must be > 0";
    add([](auto& v) { v.hres = 0; }, res);
    add([](auto& v) { v.vres = 0; }, res);
    add([](auto& v) { v.hres = -3; }, res);
    add([](auto& v) { v.vres = -1; }, res);
    add([](auto& v) { v.hres = 1 << 15, v.vres = 1 << 15; }, "view_plane: more than 2^28 pixels");
    for (const double s : {0.0, -1.0, kViewNaN, kViewInf})
        add([s](auto& v) { v.pixel_size = s; }, "view_plane: pixel_size must be finite and > 0");
    for (const double g : {0.0, -2.2, kViewNaN, kViewInf})
        add([g](auto& v) { v.gamma = g; }, "view_plane: gamma must be finite and > 0");
    for (const double z : {kViewNaN, kViewInf, -kViewInf}) add([z](auto& v) { v.zw = z; }, "view_plane: zw must be finite");
    return out;
}

TEST(ValidationView, InvalidViewPlanesAreRefused) {
    auto scene = lanecast::SceneBuilder().add(lanecast::SphereDesc{}).build();
    ASSERT_TRUE(scene.has_value()) << scene.error();
    for (const BadView& b : bad_views()) {
        SCOPED_TRACE(b.message);
        for (const auto precision : {lanecast::Precision::f32, lanecast::Precision::f64}) {
            lanecast::RenderOptions opt;
            opt.precision = precision;
            auto frame = lanecast::render(*scene, b.vp, opt);
            ASSERT_FALSE(frame.has_value());
            EXPECT_NE(frame.error().find(b.message), std::string::npos) << frame.error();
            lanecast::Frame f;
            EXPECT_EQ(lanecast::render_into(f, *scene, b.vp, opt), lanecast::Status::invalid_argument);
            lanecast::Image8 img;
            EXPECT_EQ(lanecast::render_image(img, *scene, b.vp, opt), lanecast::Status::invalid_argument);
        }
    }
}

// One range for every entry (lanecast::kMaxThreads): the tool and the Python module check theirs
// with the same check_threads. The renders run in a child under RLIMIT_AS: a count let through
// by mistake fails to start its threads there.
TEST(ValidationView, ThreadCountsOutsideTheRangeAreRefused) {
    EXPECT_EQ(lanecast::check_threads(0), "");
    EXPECT_EQ(lanecast::check_threads(lanecast::kMaxThreads), "");
    auto scene = lanecast::SceneBuilder().add(lanecast::SphereDesc{}).build();
    ASSERT_TRUE(scene.has_value()) << scene.error();
    for (const int threads : {-1, lanecast::kMaxThreads + 1, 100000}) {
        const std::string message = "threads: must be from 0 (all cores) to 1024, got " + std::to_string(threads);
        EXPECT_EQ(lanecast::check_threads(threads), message);
        // No limit under a sanitizer: its runtime maps terabytes of shadow memory.
        const std::string failed = under_address_limit(kSanitized ? RLIM_INFINITY : rlim_t(1) << 30, [&]() -> std::string {
            lanecast::RenderOptions opt;
            opt.threads = threads;
            const auto frame = lanecast::render(*scene, {}, opt);
            if (frame || frame.error() != message || frame.code() != lanecast::ErrorCode::invalid_argument)
                return "render: " + (frame ? std::string("rendered") : frame.error());
            if (lanecast::check_render(*scene, {}, opt).error() != message) return "check_render";
            lanecast::Frame f;
            if (lanecast::render_into(f, *scene, {}, opt) != lanecast::Status::invalid_argument) return "render_into";
            lanecast::Image8 image;
            if (lanecast::render_image(image, *scene, {}, opt) != lanecast::Status::invalid_argument) return "render_image";
            return "";
        });
        EXPECT_EQ(failed, "") << "threads = " << threads;
    }
}

TEST(ValidationView, SmallestValidViewRenders) {
    auto scene = lanecast::SceneBuilder().add(lanecast::SphereDesc{}).build();
    ASSERT_TRUE(scene.has_value()) << scene.error();
    lanecast::ViewPlane vp;
    vp.hres = vp.vres = 1;
    vp.pixel_size = 1e-300;
    vp.gamma = 1e-3;
    vp.zw = -1e300;
    auto frame = lanecast::render(*scene, vp, {lanecast::Precision::f64});
    ASSERT_TRUE(frame.has_value()) << frame.error();
    ASSERT_EQ(frame->id.size(), 1u);
    // The one ray starts at z = −1e300 and points away from the unit sphere: a miss showing
    // the background (black), displayed as black whatever the gamma.
    EXPECT_EQ(frame->id[0], -1);
    EXPECT_EQ(frame->t[0], std::numeric_limits<double>::infinity());
    EXPECT_EQ(frame->rgb[0], lanecast::Color{});
    EXPECT_EQ(lanecast::display(*frame, vp.gamma).rgb, (std::vector<std::uint8_t>{0, 0, 0}));
    // The same smallest view looking at the sphere from z = 2: the pixel centre is at
    // x = y = 0 (s·(0 − 1/2 + 1/2)), so it hits the front at t = 1 exactly.
    vp.zw = 2;
    frame = lanecast::render(*scene, vp, {lanecast::Precision::f64});
    ASSERT_TRUE(frame.has_value()) << frame.error();
    EXPECT_EQ(frame->id[0], 0);
    EXPECT_EQ(frame->t[0], 1.0);
}

}  // namespace
}  // namespace lctest
