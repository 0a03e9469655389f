#pragma once
// Tracers (sec. 3.7): what each pixel's hit becomes, after the hit pass.
#include "scene_impl.hpp"

#include <lanecast/render.hpp>

namespace lanecast::detail {

/// Fills frame.rgb from frame.id and frame.t.
void shade(const Scene::Impl& scene, const ViewPlane& vp, Tracer tracer, int threads, Frame& frame);

}  // namespace lanecast::detail
