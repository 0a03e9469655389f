#pragma once
/// \file py_scene.hpp
/// The Python `lanecast.Scene`: a kernel Scene and the view plane renders default to.
#include <lanecast/render.hpp>
#include <lanecast/scene.hpp>

#include <pybind11/pybind11.h>

#include <string>

namespace lanecast::python {

/// What a Python Scene holds. `view` is the scene file's view plane for load_scene, else the
/// kernel's default ViewPlane.
struct PyScene {
    Scene scene;
    ViewPlane view;
    std::string name;
};

/// Scene(spheres, planes=None, colors=None, epsilon=1e-6, quadratic="stable", precisions="both"):
/// spheres (N, 4) cx, cy, cz, r; planes (M, 6) px, py, pz, nx, ny, nz; colors (N + M, 3)
/// (default white); ids are spheres 0…N−1 then planes N…N+M−1. Raises ValueError on a wrong
/// shape or dtype, or with the kernel's message when validation fails.
[[nodiscard]] PyScene scene_from_arrays(pybind11::handle spheres, pybind11::handle planes, pybind11::handle colors,
                                        double epsilon, const std::string& quadratic, const std::string& precisions);

/// A scene file (scenefile/'s JSON format) or a built-in scene name, built with the
/// given settings. Raises ValueError with the loader's one-line message ("PATH: objects[3]: ...").
[[nodiscard]] PyScene scene_from_file(const std::string& path, const std::string& quadratic,
                                      const std::string& precisions);

/// Scene.intersect and Scene.occluded, and the Scene class itself, added to module `m`.
void bind_scene(pybind11::module_& m);

}  // namespace lanecast::python
