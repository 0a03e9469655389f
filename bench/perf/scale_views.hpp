#pragma once
/// \file scale_views.hpp
/// The views of issue 20 ("views at scale") over the scale workload's cloud of spheres
/// (scale_workload.hpp: N random spheres filling the cube [−1, 1]³, radius ∝ N^(−1/3)), at any
/// resolution: the orthographic view plane over the cube's face, a pinhole camera outside the
/// cloud and one inside it. Header-only and depending on the public API alone, so that tests
/// and tools can render exactly the views the benchmark rows time.
#include <lanecast/render.hpp>

#include <algorithm>
#include <array>
#include <string_view>

namespace lanecast::bench {

enum class ScaleView { orthographic, pinhole_outside, pinhole_inside };

inline constexpr std::array<ScaleView, 3> kScaleViews{ScaleView::orthographic, ScaleView::pinhole_outside,
                                                      ScaleView::pinhole_inside};

/// The view's part of a benchmark name: "orthographic", "pinhole-outside", "pinhole-inside".
[[nodiscard]] constexpr std::string_view view_name(ScaleView v) noexcept {
    switch (v) {
        case ScaleView::orthographic: return "orthographic";
        case ScaleView::pinhole_outside: return "pinhole-outside";
        case ScaleView::pinhole_inside: return "pinhole-inside";
    }
    return "?";
}

/// A view plane and the camera that renders through it (RenderOptions::camera).
struct ViewSetup {
    ViewPlane plane;
    Camera camera;
};

/// View `v` at hres × vres pixels (both > 0); gamma 1. Whatever the aspect ratio, the smaller
/// dimension (orthographic, pinhole-outside) or the width (pinhole-inside) sets the scale, so a
/// wider frame shows the same centre and more around it.
/// - orthographic: rays along −z from zw = 2 (in front of every sphere), the pixel size such
///   that the cube's 2 units plus 5 % fill the smaller dimension.
/// - pinhole-outside: eye (0, 0.3, 3.2) looking at the origin (the scale workload's pinhole
///   rays); the cube's silhouette spans tan ±0.47 of the axis, so d = 2 over a half-dimension
///   of 1 leaves it ~94 % of the smaller dimension.
/// - pinhole-inside: eye (0.1, 0.05, 0.2) inside the cloud looking at (1, 0.3, −0.6), 90°
///   horizontal field of view (half-width 1 at d = 1): every ray starts among the spheres.
[[nodiscard]] inline ViewSetup scale_view(ScaleView v, int hres, int vres) {
    const double smaller = double(std::min(hres, vres));
    ViewSetup s;
    s.plane.hres = hres, s.plane.vres = vres;
    switch (v) {
        case ScaleView::orthographic:
            s.plane.pixel_size = 2.1 / smaller;
            s.plane.zw = 2;
            break;
        case ScaleView::pinhole_outside:
            s.plane.pixel_size = 2 / smaller;
            s.camera = {Projection::pinhole, {.eye = {0, 0.3, 3.2}, .look_at = {0, 0, 0}, .distance = 2}};
            break;
        case ScaleView::pinhole_inside:
            s.plane.pixel_size = 2 / double(hres);
            s.camera = {Projection::pinhole, {.eye = {0.1, 0.05, 0.2}, .look_at = {1, 0.3, -0.6}, .distance = 1}};
            break;
    }
    return s;
}

}  // namespace lanecast::bench
