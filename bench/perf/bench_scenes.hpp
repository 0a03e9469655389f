#pragma once
/// \file bench_scenes.hpp
/// The scenes the benchmarks run: one kernel Scene and one scalar_ref World<double> built from
/// the same objects, so every engine answers the same question.
#include "embree_engine.hpp"

#include <lanecast/lanecast.hpp>
#include <scalar_ref/world.hpp>
#include <lanecast/scenefile/scene_file.hpp>

#include <memory>
#include <string>

namespace lanecast::bench {

/// A scene as every engine sees it. `world` holds the objects in id order, with the kernel's
/// values (centres, radii, normalized plane normals, colours, epsilon, background).
struct BenchScene {
    std::string name;
    ViewPlane view;                                   ///< the scene's own view plane
    Scene scene;                                      ///< float and double (scale_scene: float)
    std::unique_ptr<scalar_ref::World<double>> world;  ///< the reference; its vp is set per run
    mutable std::unique_ptr<EmbreeEngine> embree;      ///< built on first use (embree_of)
};

/// Builds a BenchScene from a description. Exits with status 2 and a one-line error if the
/// description does not build (the built-in scenes always do).
[[nodiscard]] std::unique_ptr<BenchScene> make_bench_scene(const scenefile::SceneDescription& desc);

/// A BenchScene of an already built `scene`: the reference world is made from its objects.
[[nodiscard]] std::unique_ptr<BenchScene> make_bench_scene(std::string name, const ViewPlane& view, Scene scene);

/// The built-in scene `name` (lanecast::scenefile::load_builtin), built once and cached.
[[nodiscard]] const BenchScene& builtin_scene(const std::string& name);

/// make_random_scene(count, seed = count) (the generator of the built-in random-N scenes),
/// built once per count and cached.
[[nodiscard]] const BenchScene& random_scene(std::size_t count);

/// The scale workload's scene of n spheres ("random-<n>", scale_spheres(n), scale_builder with
/// Accel::automatic, float only: the rows that use it render in float, and at 10^7 spheres a
/// double copy would cost gigabytes), built once per n and cached. Its view is the default
/// view plane: the rows bring their own (scale_views.hpp).
[[nodiscard]] const BenchScene& scale_scene(std::size_t n);

/// The Embree scene of `s`, committed on first use. Precondition: embree_available().
[[nodiscard]] const EmbreeEngine& embree_of(const BenchScene& s);

/// The scalar reference's view plane for a lanecast view plane.
[[nodiscard]] scalar_ref::ViewPlane to_reference(const ViewPlane& vp);

/// `vp` with `factor` times fewer pixels per axis over the same window (pixel size × factor,
/// resolution rounded up). Used where the scalar reference would take minutes at full size;
/// brute force costs the same per ray at any resolution, so its rays/s stay comparable.
[[nodiscard]] ViewPlane reduced(const ViewPlane& vp, int factor);

}  // namespace lanecast::bench
