// Degenerate pinhole cameras are refused with their one-line error (docs/design.md §13), by
// check_camera and by every render entry; valid cameras and the orthographic default pass.
#include <lanecast/lanecast.hpp>

#include <gtest/gtest.h>

#include <ostream>

#include <cmath>
#include <limits>
#include <string>

namespace {

using lanecast::Camera;
using lanecast::PinholeCamera;
using lanecast::Projection;

Camera pinhole(PinholeCamera p) { return Camera{Projection::pinhole, p}; }

struct Refused {
    const char* name;
    PinholeCamera camera;
    const char* error;
};

// Test names print the case's name, not its bytes (a pointer among them would change per build).
void PrintTo(const Refused& r, std::ostream* os) { *os << r.name; }

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const Refused kRefused[] = {
    {"eye_equals_look_at", {{1, 2, 3}, {1, 2, 3}, {0, 1, 0}, 400, 1}, "camera: eye equals look_at"},
    {"up_zero", {{0, 0, 500}, {}, {0, 0, 0}, 400, 1}, "camera: up must be non-zero"},
    {"up_parallel", {{0, 0, 500}, {}, {0, 0, 2}, 400, 1}, "camera: up is parallel to eye - look_at"},
    {"up_antiparallel", {{0, 300, 0}, {}, {0, -1, 0}, 400, 1}, "camera: up is parallel to eye - look_at"},
    {"distance_zero", {{0, 0, 500}, {}, {0, 1, 0}, 0, 1}, "camera: distance must be finite and > 0"},
    {"distance_negative", {{0, 0, 500}, {}, {0, 1, 0}, -400, 1}, "camera: distance must be finite and > 0"},
    {"distance_nan", {{0, 0, 500}, {}, {0, 1, 0}, kNan, 1}, "camera: distance must be finite and > 0"},
    {"distance_inf", {{0, 0, 500}, {}, {0, 1, 0}, kInf, 1}, "camera: distance must be finite and > 0"},
    {"zoom_zero", {{0, 0, 500}, {}, {0, 1, 0}, 400, 0}, "camera: zoom must be finite and > 0"},
    {"zoom_inf", {{0, 0, 500}, {}, {0, 1, 0}, 400, kInf}, "camera: zoom must be finite and > 0"},
    {"zoom_nan", {{0, 0, 500}, {}, {0, 1, 0}, 400, kNan}, "camera: zoom must be finite and > 0"},
    {"eye_nan", {{kNan, 0, 500}, {}, {0, 1, 0}, 400, 1}, "camera: eye must be finite"},
    {"look_at_inf", {{0, 0, 500}, {0, kInf, 0}, {0, 1, 0}, 400, 1}, "camera: look_at must be finite"},
    {"up_nan", {{0, 0, 500}, {}, {0, kNan, 0}, 400, 1}, "camera: up must be finite"},
    {"eye_minus_look_at_overflows", {{1e308, 0, 0}, {-1e308, 0, 0}, {0, 1, 0}, 400, 1}, "camera: eye - look_at overflows"},
};

class RefusedCamera : public testing::TestWithParam<Refused> {};

lanecast::Scene one_sphere() {
    auto s = lanecast::SceneBuilder{}.add(lanecast::SphereDesc{{0, 0, 0}, 50, {1, 0, 0}}).build();
    EXPECT_TRUE(s.has_value());
    return *s;
}

TEST_P(RefusedCamera, EveryEntryRefusesWithTheError) {
    const Refused& c = GetParam();
    EXPECT_EQ(lanecast::check_camera(pinhole(c.camera)), c.error);
    const lanecast::Scene scene = one_sphere();
    lanecast::RenderOptions opt;
    opt.camera = pinhole(c.camera);
    for (auto p : {lanecast::Precision::f32, lanecast::Precision::f64}) {
        opt.precision = p;
        const auto f = lanecast::render(scene, {}, opt);
        ASSERT_FALSE(f.has_value());
        EXPECT_EQ(f.error(), c.error);
        lanecast::Frame frame;
        EXPECT_EQ(lanecast::render_into(frame, scene, {}, opt), lanecast::Status::invalid_argument);
        lanecast::Image8 image;
        EXPECT_EQ(lanecast::render_image(image, scene, {}, opt), lanecast::Status::invalid_argument);
        EXPECT_TRUE(image.rgb.empty());
    }
}

INSTANTIATE_TEST_SUITE_P(Pinhole, RefusedCamera, testing::ValuesIn(kRefused),
                         [](const testing::TestParamInfo<Refused>& i) { return std::string(i.param.name); });

TEST(PinholeValidation, FloatRangeIsCheckedForFloatRendersOnly) {
    const lanecast::Scene scene = one_sphere();
    lanecast::RenderOptions opt;
    opt.camera = pinhole({{0, 0, 1e39}, {}, {0, 1, 0}, 400, 1});
    opt.precision = lanecast::Precision::f32;
    const auto f = lanecast::render(scene, {}, opt);
    ASSERT_FALSE(f.has_value());
    EXPECT_EQ(f.error(), "camera: eye, distance or view-plane extent beyond float's range (render in double)");
    opt.precision = lanecast::Precision::f64;
    EXPECT_TRUE(lanecast::render(scene, {}, opt).has_value());
}

TEST(PinholeValidation, ValidCamerasPass) {
    EXPECT_EQ(lanecast::check_camera(Camera{}), "");
    EXPECT_EQ(lanecast::check_camera(pinhole({})), "");
    EXPECT_EQ(lanecast::check_camera(pinhole({{3, -2, 7}, {1, 1, 1}, {0.3, 5, -1}, 1e-3, 1e3})), "");
    // An orthographic camera ignores its (degenerate) pinhole fields.
    EXPECT_EQ(lanecast::check_camera(Camera{Projection::orthographic, {{}, {}, {}, -1, 0}}), "");
}

TEST(PinholeValidation, DefaultCameraLooksDownMinusZThroughTheCentre) {
    // 2×2 pixels of size 1: x, y = ±0.5, D = (±0.5, ±0.5, −400), the eye at (0, 0, 500).
    const lanecast::ViewPlane vp{2, 2, 1.0, 1.0, 100.0};
    const auto r = lanecast::pinhole_ray<double>(PinholeCamera{}, vp, 0, 1);
    const double n = std::sqrt(0.5 * 0.5 * 2 + 400.0 * 400.0);
    EXPECT_EQ(r.ox, 0);
    EXPECT_EQ(r.oz, 500);
    EXPECT_NEAR(r.dx, 0.5 / n, 1e-16);
    EXPECT_NEAR(r.dy, -0.5 / n, 1e-16);
    EXPECT_NEAR(r.dz, -400 / n, 1e-16);
}

}  // namespace
