#pragma once
/// \file render_support.hpp
/// Random render scenes (spheres in front of, straddling and behind the view plane, partly
/// outside the window, at odd view sizes and pixel sizes) and frame comparisons.
#include "random_scene.hpp"
#include "ulp.hpp"

#include <lanecast/lanecast.hpp>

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

/// Number of pixels whose id or t bits differ; the first few are reported as failures.
[[nodiscard]] long count_differences(const lanecast::Frame& a, const lanecast::Frame& b, const std::string& what);

/// True if a 4-neighbour of pixel i of a hres-wide id map has a different id.
[[nodiscard]] bool is_silhouette(const std::vector<int>& id, int hres, int vres, std::size_t i);

}  // namespace lctest
