#pragma once
/// \file render_support.hpp
/// Random render scenes (spheres in front of, straddling and behind the view plane, partly
/// outside the window, at odd view sizes and pixel sizes) and frame comparisons.
#include "random_scene.hpp"
#include "ulp.hpp"

#include <lanecast/lanecast.hpp>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace lctest {

/// A view and the objects in front of it.
struct RenderScene {
    std::string name;
    lanecast::ViewPlane vp;
    std::vector<ObjectDesc> objects;
    double epsilon = 1e-6;  ///< the scene's root-acceptance epsilon
};

/// `spheres` random spheres for view `vp` (centres up to 1.3× the half-window beyond it,
/// radii from a tenth of a pixel to half the window, z from 3 window-sizes below zw to above
/// it, so some straddle the plane and some lie behind it), plus `planes` random planes.
[[nodiscard]] RenderScene random_render_scene(Rng& rng, const std::string& name, lanecast::ViewPlane vp, int spheres,
                                              int planes);

/// The sweep of render scenes for the suite seed: 1..2000 spheres, with and without planes,
/// views 37×23, 1×1, 200×3, 64×48 with huge pixels (s = 1e4) and more, and two scenes with a
/// large epsilon (which hides near roots: straddling spheres show their far side or nothing).
[[nodiscard]] std::vector<RenderScene> render_sweep(std::uint64_t seed);

/// Renders and fails the test (returning an empty frame) if the render is refused.
[[nodiscard]] lanecast::Frame render_or_fail(const lanecast::Scene& scene, const lanecast::ViewPlane& vp,
                                             const lanecast::RenderOptions& opt);

/// The render precision of T.
template <class T>
[[nodiscard]] constexpr lanecast::Precision precision_of() {
    return sizeof(T) == sizeof(float) ? lanecast::Precision::f32 : lanecast::Precision::f64;
}

/// Pixel (r, c)'s ray as the renderer forms it in T (eq. 3.10).
template <class T>
[[nodiscard]] lanecast::Ray<T> pixel_ray(const lanecast::ViewPlane& vp, int r, int c) {
    const T s = T(vp.pixel_size);
    return {s * T((c + 0.5) - 0.5 * vp.hres), s * T((r + 0.5) - 0.5 * vp.vres), T(vp.zw), T(0), T(0), T(-1)};
}

/// Renders `objects` through `vp` in T for every config, binned and unbinned, and calls
/// check(frame, scene, config) for each render (inside SCOPED_TRACEs naming both).
template <class T, class Check>
void for_each_render(const std::vector<ObjectDesc>& objects, const lanecast::ViewPlane& vp, Check&& check) {
    for_each_config([&](const Config& c) {
        auto scene = builder_for(objects, c).build();
        ASSERT_TRUE(scene.has_value()) << scene.error();
        for (const bool binning : {true, false}) {
            SCOPED_TRACE(binning ? "binned" : "unbinned");
            lanecast::RenderOptions opt;
            opt.precision = precision_of<T>();
            opt.binning = binning;
            const lanecast::Frame f = render_or_fail(*scene, vp, opt);
            ASSERT_EQ(f.id.size(), std::size_t(vp.hres) * std::size_t(vp.vres));
            check(f, *scene, c);
        }
    });
}

/// Number of pixels whose id or t bits differ; the first few are reported as failures.
/// The benchmarks' random-100000 scene (scenefile::make_random_scene(100000, 100000)), built once.
[[nodiscard]] const lanecast::Scene& random_100000();

/// Pixels of `f` that hit something.
[[nodiscard]] long hits_in(const lanecast::Frame& f);

[[nodiscard]] long count_differences(const lanecast::Frame& a, const lanecast::Frame& b, const std::string& what);

/// True if a 4-neighbour of pixel i of a hres-wide id map has a different id.
[[nodiscard]] bool is_silhouette(const std::vector<int>& id, int hres, int vres, std::size_t i);

}  // namespace lctest
