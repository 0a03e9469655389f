#pragma once
// The hit pass of a render: fills frame.t and frame.id for every pixel of the view.
#include "scene_impl.hpp"

#include <lanecast/render.hpp>

namespace lanecast::detail {

/// Pixels per tile, chosen by measurement (README, Performance): 8 columns (one packet) by
/// kTileRows rows.
inline constexpr int kTileCols = 8;
inline constexpr int kTileRows = 8;

/// Precondition: the view plane is valid and the scene supports T.
template <class T>
void render_hits(const Scene::Impl& scene, const ViewPlane& vp, const RenderOptions& opt, int threads, Frame& frame);

}  // namespace lanecast::detail
