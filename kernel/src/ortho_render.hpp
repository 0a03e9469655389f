#pragma once
// The hit pass of a render: fills frame.t and frame.id for every pixel of the view.
#include "bins.hpp"
#include "scene_impl.hpp"

#include <lanecast/render.hpp>

namespace lanecast::detail {


/// Where the hit pass writes, per pixel (row 0 = bottom): t and id, and/or display bytes
/// (rgb8, PNG row order) taken from palette8 (4-byte entries per id + 1, the 4th padding).
/// Null targets are skipped.
struct HitTargets {
    double* t;
    std::int32_t* id;
    const std::uint8_t* palette8;
    std::uint8_t* rgb8;
};

/// Precondition: the view plane is valid and the scene supports T.
template <class T>
void render_hits(const Scene::Impl& scene, const ViewPlane& vp, const RenderOptions& opt, int threads,
                 const HitTargets& out);

}  // namespace lanecast::detail
