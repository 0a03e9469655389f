#pragma once
/// \file scale_workload.hpp
/// General rays at scale (docs/design.md §9, §12): N random spheres filling the cube [−1, 1]³
/// with radius 0.5·N^(−1/3) (so a ray meets about the same number of spheres at every N),
/// pinhole rays in 4×2-pixel packets from outside the cube, incoherent rays from inside it in
/// random directions, and shadow segments towards a light for occlusion.
#include <lanecast/lanecast.hpp>

#include <cstddef>
#include <vector>

namespace lanecast::bench {

/// The sphere counts of the scale benchmarks.
inline constexpr std::size_t kScaleCounts[] = {1000, 10000, 100000, 1000000};

/// The scene's spheres (seed = n), as descriptions.
[[nodiscard]] std::vector<SphereDesc> scale_spheres(std::size_t n);

/// A builder holding `spheres` with the acceleration `accel`.
[[nodiscard]] SceneBuilder scale_builder(const std::vector<SphereDesc>& spheres, Accel accel);

/// 128×128 pinhole rays (eye (0, 0.3, 3.2) looking at the origin), as 2048 packets of 4×2 pixels.
[[nodiscard]] std::vector<RayPacket<float>> pinhole_packets();
/// 16384 rays from random points inside the cube in uniformly random unit directions.
[[nodiscard]] std::vector<Ray<float>> incoherent_rays(std::size_t n_spheres);
/// 16384 shadow segments from random points in the cube to the light (3, 3, 3): d = light − o,
/// interval (epsilon, 1).
[[nodiscard]] std::vector<Ray<float>> shadow_rays(std::size_t n_spheres);

/// The same rays in double (exact widening).
[[nodiscard]] std::vector<RayPacket<double>> widen(const std::vector<RayPacket<float>>& p);
[[nodiscard]] std::vector<Ray<double>> widen(const std::vector<Ray<float>>& r);

}  // namespace lanecast::bench
