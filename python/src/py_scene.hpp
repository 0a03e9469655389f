#pragma once
/// \file py_scene.hpp
/// The Python `lanecast.Scene`: a kernel Scene and the view plane renders default to.
#include <lanecast/render.hpp>
#include <lanecast/scene.hpp>

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace lanecast::python {

/// What a Python Scene holds. `view` and `camera` are the scene file's for load_scene (renders
/// default to them), else the kernel's default ViewPlane and the orthographic camera. `planes`
/// are the planes as given (normals not normalized), in id order: with scene.sphere(id) and
/// scene.color(id) they rebuild the same scene bit for bit (scene_pickle.cpp).
struct PyScene {
    Scene scene;
    ViewPlane view;
    std::string name;
    Camera camera{};
    std::vector<PlaneDesc> planes;
};

/// Scene(spheres, planes=None, colors=None, epsilon=1e-6, quadratic="stable", precisions="both"):
/// spheres (N, 4) cx, cy, cz, r; planes (M, 6) px, py, pz, nx, ny, nz; colors (N + M, 3)
/// (default white); ids are spheres 0…N−1 then planes N…N+M−1. Raises ValueError on a wrong
/// shape or dtype, or with the kernel's message when validation fails.
[[nodiscard]] PyScene scene_from_arrays(pybind11::handle spheres, pybind11::handle planes, pybind11::handle colors,
                                        double epsilon, const std::string& quadratic, const std::string& precisions);

/// A scene file (scenefile/'s JSON format; a str or os.PathLike) or a built-in scene name,
/// built with the given settings. Raises ValueError with the loader's one-line message
/// ("PATH: objects[3]: ...").
[[nodiscard]] PyScene scene_from_file(pybind11::handle path, const std::string& quadratic,
                                      const std::string& precisions);

/// "stable" or "textbook"; "both", "float" or "double": the names of the scene's settings.
[[nodiscard]] std::string quadratic_name(const Scene& scene);
[[nodiscard]] std::string precisions_name(const Scene& scene);

/// Scene.intersect and Scene.occluded, and the Scene class itself, added to module `m`.
void bind_scene(pybind11::module_& m);

/// Scene.cast_rays and its result class CastResult (cast_rays.cpp).
void bind_cast_rays(pybind11::class_<PyScene>& scene, pybind11::module_& m);

/// Scene's __getstate__ / __setstate__ (scene_pickle.cpp).
void bind_pickle(pybind11::class_<PyScene>& scene);

}  // namespace lanecast::python
