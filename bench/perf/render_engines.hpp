#pragma once
/// \file render_engines.hpp
/// One render benchmark per engine: a whole orthographic render from the scene object to 8-bit
/// pixel colours (everything that depends on the view is timed; PNG writing is not).
#include "bench_scenes.hpp"

#include <functional>
#include <string>

namespace lanecast::bench {

/// A scene and the view it is rendered through.
struct RenderCase {
    std::string key;                                   ///< unique per (scene, view); caches the reference
    std::function<const BenchScene&()> scene;          ///< built on first use
    std::function<ViewPlane(const BenchScene&)> view;  ///< e.g. the scene's own view plane
};

/// lanecast::render_into + display with `opt`; checked once against the reference.
void register_kernel_render(const std::string& name, const RenderCase& rc, const RenderOptions& opt);

/// lanecast::render_image with `opt` (the fused path straight to display bytes). Checked once:
/// render_into's frame against the reference, and render_image's bytes equal to display()'s.
void register_kernel_image_render(const std::string& name, const RenderCase& rc, const RenderOptions& opt);

/// World<double>::render_scene (its display step included), one thread. Where the full view
/// would cost more than 1e8 ray–object tests (random-100000: 1.6e10, minutes per render) the
/// view is reduced over the same window (see reduced()) and the label says so: brute force
/// costs the same per ray at any resolution, so rays/s stay comparable.
void register_scalar_ref_render(const std::string& name, const RenderCase& rc);

/// EmbreeEngine::render_into (rows of 8 pixels, rtcIntersect8) + lanecast::display, with
/// FTZ/DAZ on during Embree's runs only; checked once against the reference.
void register_embree_render(const std::string& name, const RenderCase& rc);

}  // namespace lanecast::bench
