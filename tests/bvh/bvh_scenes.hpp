#pragma once
/// \file bvh_scenes.hpp
/// Scenes and rays that stress the BVH's culling (docs/design.md §12): radii over six decades,
/// nested and exactly duplicated spheres, spheres far away, planes mixed in; rays from inside
/// boxes and spheres, grazing silhouettes, with zero direction components, NaN lanes and
/// intervals. Each scene is built twice, brute force and BVH, from the same builder.
#include "random_scene.hpp"

#include <lanecast/lanecast.hpp>

#include <cstdint>
#include <vector>

namespace lctest {

/// A stress scene of `spheres` spheres (plus `planes` planes at random insertion positions).
[[nodiscard]] std::vector<ObjectDesc> bvh_objects(Rng& rng, int spheres, int planes);

/// A ray against the objects: aimed at (or grazing, or starting inside) a random sphere, or
/// random; some direction components are exactly ±0; a few rays are NaN, inf or zero.
[[nodiscard]] lanecast::Ray<double> bvh_ray(Rng& rng, const std::vector<ObjectDesc>& objects);

/// An interval for a ray: mostly the default (epsilon, +inf); sometimes tmin/tmax at a root
/// of the brute-force answer `t_hit` (exact strictness), tmax = 0, tmin >= tmax, NaN, huge.
template <class T>
[[nodiscard]] lanecast::Interval<T> bvh_interval(Rng& rng, T t_hit, T epsilon);

/// The pair of scenes: `.first` brute force (Accel::none), `.second` BVH (Accel::bvh).
struct ScenePair {
    lanecast::Scene brute, bvh;
};
[[nodiscard]] ScenePair build_pair(const std::vector<ObjectDesc>& objects, const Config& c);

}  // namespace lctest
