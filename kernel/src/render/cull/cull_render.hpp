#pragma once
// The culled hit pass (docs/design.md §10, §13): renders of scenes with a BVH walk the tree
// front to back per screen region, both cameras, instead of binning every sphere per view.
#include "render/hit_targets.hpp"
#include "scene/scene_impl.hpp"

#include <lanecast/render.hpp>

namespace lanecast::detail {

/// Spheres from which a scene's own BVH (Accel::automatic) renders faster than per-view
/// binning (measured on random clouds, docs/performance.md "Views at scale"): orthographic
/// views; pinhole views from outside the tree's top boxes; from inside them.
inline constexpr std::size_t kCullOrthoFrom = 200000;
inline constexpr std::size_t kCullOutsideFrom = 30000;
inline constexpr std::size_t kCullInsideFrom = 1000;

/// Whether the culled pass renders this view: a BVH (forced, or automatic and past the
/// crossover), the stable formulation, and for the pinhole camera view-plane slopes below 2^10
/// and a half pixel wider than 2^-16 radians (other views bin instead).
[[nodiscard]] bool culls(const Scene::Impl& scene, const ViewPlane& vp, const Camera& camera) noexcept;

/// Precondition: culls(scene, vp, opt.camera), the view and camera are valid, T is supported.
/// Fills `out` and, when opt.stats is set, the counts.
template <class T>
void render_hits_culled(const Scene::Impl& scene, const ViewPlane& vp, const RenderOptions& opt, int threads,
                        const HitTargets& out);

}  // namespace lanecast::detail
