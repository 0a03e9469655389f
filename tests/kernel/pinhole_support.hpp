#pragma once
/// \file pinhole_support.hpp
/// Pinhole views for the tests: the eyes of the figures (inside the sphere cluster, far away,
/// looking up, zoomed), and the general packet path's answers on the renderer's own rays.
#include <lanecast/lanecast.hpp>

#include <string>
#include <vector>

namespace lctest {

/// A named pinhole camera.
struct NamedCamera {
    std::string name;
    lanecast::PinholeCamera camera;
};

/// The eyes used for the chapter's figures (their objects lie within ±110 of the origin):
/// "default" (the §13 default), "in_sphere" (inside a sphere of every figure), "cluster"
/// (among the opener's spheres), "far"
/// (2e4 away, zoomed in to frame the figure), "up" (below, looking up), "zoomed" (zoom 4), and
/// "oblique" (an up vector off the axes).
[[nodiscard]] std::vector<NamedCamera> figure_cameras();

/// The general packet path on pinhole_ray's rays: Scene::intersect(RayPacket<T>) per 8 pixels
/// of a row, t widened to double (frame.rgb left empty).
template <class T>
[[nodiscard]] lanecast::Frame packet_path_frame(const lanecast::Scene& scene, const lanecast::ViewPlane& vp,
                                                const lanecast::PinholeCamera& cam);

}  // namespace lctest
