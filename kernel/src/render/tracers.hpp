#pragma once
// Tracers (sec. 3.7): what each pixel's hit becomes, after the hit pass.
#include "scene/scene_impl.hpp"

#include <lanecast/render.hpp>

namespace lanecast::detail {

/// Fills frame.rgb from frame.id and frame.t (the normal tracer recasts each pixel's ray of `camera`).
void shade(const Scene::Impl& scene, const ViewPlane& vp, const Camera& camera, Tracer tracer, int threads, Frame& frame);

}  // namespace lanecast::detail
