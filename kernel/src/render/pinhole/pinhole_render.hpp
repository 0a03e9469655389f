#pragma once
// The hit pass of a pinhole render (docs/design.md §13): fills the same targets as the
// orthographic pass (hit_targets.hpp) for the rays of pinhole_ray.
#include "render/hit_targets.hpp"
#include "scene/scene_impl.hpp"

#include <lanecast/render.hpp>

namespace lanecast::detail {

/// Precondition: the view plane and opt.camera (a pinhole) are valid and the scene supports T.
template <class T>
void render_hits_pinhole(const Scene::Impl& scene, const ViewPlane& vp, const RenderOptions& opt, int threads,
                         const HitTargets& out);

/// The general packet path on the renderer's rays (Scene::intersect(RayPacket) per 8 pixels of
/// a row): the reference the pinhole fast path must equal, and the path textbook scenes take.
template <class T>
void render_hits_pinhole_packets(const Scene::Impl& scene, const ViewPlane& vp, const PinholeCamera& cam,
                                 int threads, const HitTargets& out);

}  // namespace lanecast::detail
