#pragma once
// The hit pass of a render: fills frame.t and frame.id for every pixel of the view.
#include "render/hit_targets.hpp"
#include "scene/scene_impl.hpp"

#include <lanecast/render.hpp>

namespace lanecast::detail {

/// Precondition: the view plane is valid and the scene supports T.
template <class T>
void render_hits(const Scene::Impl& scene, const ViewPlane& vp, const RenderOptions& opt, int threads,
                 const HitTargets& out);

}  // namespace lanecast::detail
