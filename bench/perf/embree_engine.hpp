#pragma once
/// \file embree_engine.hpp
/// The peer engine: Embree 3 with rtcIntersect8 (docs/design.md §9). Spheres are one
/// RTC_GEOMETRY_TYPE_SPHERE_POINT geometry, planes one user geometry. This header does not
/// include Embree: without it (embree_absent.cpp) embree_available() is false.
#include <lanecast/lanecast.hpp>

#include <memory>
#include <span>

namespace lanecast::bench {

/// A committed Embree scene (device "threads=1"), immutable after construction.
class EmbreeEngine {
public:
    virtual ~EmbreeEngine() = default;
    /// Nearest hit of every ray, one rtcIntersect8 per packet: tnear = the scene's epsilon,
    /// tfar = +inf; ids are the kernel's object ids. `coherent` selects the context flag.
    /// Precondition: hits.size() == rays.size().
    virtual void intersect(std::span<const RayPacket<float>> rays, std::span<HitPacket<float>> hits,
                           bool coherent) const = 0;
    /// Orthographic render through `vp` in rows of 8 pixels (rtcIntersect8, coherent), written
    /// like lanecast::render_into with the colour tracer: frame.id, frame.t, frame.rgb.
    virtual void render_into(Frame& frame, const ViewPlane& vp) const = 0;
};

/// Whether this build has Embree.
[[nodiscard]] bool embree_available() noexcept;

/// The Embree scene of `scene`'s objects (rtcCommitScene happens here, outside any timing),
/// or nullptr when Embree is not available.
[[nodiscard]] std::unique_ptr<EmbreeEngine> make_embree(const Scene& scene);

/// FTZ and DAZ on for this thread while alive (Embree's documented requirement for speed);
/// the previous modes are restored on destruction, so no other engine runs with them.
class FlushDenormals {
public:
    FlushDenormals() noexcept;
    ~FlushDenormals();
    FlushDenormals(const FlushDenormals&) = delete;
    FlushDenormals& operator=(const FlushDenormals&) = delete;

private:
    [[maybe_unused]] unsigned ftz_, daz_;  ///< the modes to restore (unused in builds without Embree)
};

}  // namespace lanecast::bench
