#pragma once
/// \file random_scene.hpp
/// Seeded random scenes (spheres and planes in random insertion order) and random rays
/// that exercise the chapter's situations: hits, misses, origins inside spheres, spheres
/// behind the origin (Figures 3.4 and 3.8), unnormalized directions.
#include "rng.hpp"
#include "test_config.hpp"

#include <lanecast/lanecast.hpp>

#include <string>
#include <vector>

namespace lctest {

/// Which kinds of object a random scene holds.
enum class Mix { spheres, planes, mixed };

/// "spheres", "planes", "mixed".
[[nodiscard]] const char* name(Mix m);

/// One object description in insertion order.
struct ObjectDesc {
    bool is_sphere = true;
    lanecast::SphereDesc sphere;
    lanecast::PlaneDesc plane;
};

/// A sphere object.
[[nodiscard]] ObjectDesc sphere(lanecast::Vec3 c, double r);
/// A plane object (normal as given; the kernel normalizes it).
[[nodiscard]] ObjectDesc plane(lanecast::Vec3 p, lanecast::Vec3 n);

/// `count` objects: spheres with centres in [−10, 10]³ and radii 0.3..4, planes through
/// points of [−12, 12]³ with random unnormalized normals. `mixed` holds at least one of each
/// kind when count ≥ 2, in random order.
[[nodiscard]] std::vector<ObjectDesc> random_objects(Rng& rng, int count, Mix mix);

/// A builder holding `objects` with the config's ISA and formulation and `epsilon`.
[[nodiscard]] lanecast::SceneBuilder builder_for(const std::vector<ObjectDesc>& objects, const Config& c,
                                                 double epsilon = 1e-6);

/// A random ray in double for `scene` (origins in [−15, 15]³): 40% aimed at a point near
/// a sphere, 15% starting inside a sphere, 15% aimed away from a sphere (it lies behind the
/// origin), the rest random. The direction has length log-uniform in [0.1, 10].
[[nodiscard]] lanecast::Ray<double> random_ray(Rng& rng, const lanecast::Scene& scene);

/// A random origin for rays of direction `d` (shared by a packet): near the line through a
/// sphere's centre along d (so that many hit), inside a sphere, or anywhere in [−15, 15]³.
[[nodiscard]] lanecast::Vec3 random_origin(Rng& rng, const lanecast::Scene& scene, const lanecast::Vec3& d);

/// The ray rounded to T, component by component (what the kernel and reference receive).
template <class T>
[[nodiscard]] lanecast::Ray<T> to_real(const lanecast::Ray<double>& r) {
    return {T(r.ox), T(r.oy), T(r.oz), T(r.dx), T(r.dy), T(r.dz)};
}

}  // namespace lctest
