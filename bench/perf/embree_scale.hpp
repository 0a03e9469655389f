#pragma once
/// \file embree_scale.hpp
/// Embree 3 for the scale benchmarks: one static scene of spheres (SPHERE_POINT, build quality
/// high, device "threads=1"), queried with rtcIntersect8/1 and rtcOccluded8/1 as an expert
/// would. Without Embree (embree_scale_absent.cpp) make_embree_spheres returns nullptr.
#include <lanecast/lanecast.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace lanecast::bench {

class EmbreeSpheres {
public:
    virtual ~EmbreeSpheres() = default;
    /// Nearest hits, tnear = epsilon, tfar = +inf; ids are the spheres' indices.
    virtual void intersect8(std::span<const RayPacket<float>> rays, std::span<HitPacket<float>> hits, bool coherent) const = 0;
    virtual void intersect1(std::span<const Ray<float>> rays, std::span<Hit<float>> hits) const = 0;
    /// Occlusion with the interval (epsilon, tmax).
    virtual void occluded8(std::span<const RayPacket<float>> rays, std::span<LaneMask> out, float tmax) const = 0;
    virtual void occluded1(std::span<const Ray<float>> rays, std::span<std::uint8_t> out, float tmax) const = 0;
};

/// Builds and commits the scene (the commit is what build/<n>/embree times).
[[nodiscard]] std::unique_ptr<EmbreeSpheres> make_embree_spheres(const std::vector<SphereDesc>& spheres, float epsilon);

}  // namespace lanecast::bench
