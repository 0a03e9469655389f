// The Python module `lanecast` (docs/design.md §16): Scene, CastResult, load_scene, render,
// camera_rays, version, MAX_THREADS.
#include "py_scene.hpp"
#include "render_binding.hpp"

#include <lanecast/threads.hpp>

#include <pybind11/pybind11.h>

#include <string>

PYBIND11_MODULE(lanecast, m) {
    namespace py = pybind11;
    using namespace pybind11::literals;
    m.doc() = "lanecast: SIMD ray casting of spheres and planes on numpy arrays";
    m.attr("version") = LANECAST_VERSION;
    m.attr("__version__") = LANECAST_VERSION;
    // The largest threads= any call accepts (lanecast::kMaxThreads, docs/design.md §17).
    m.attr("MAX_THREADS") = lanecast::kMaxThreads;
    lanecast::python::bind_scene(m);
    m.def("load_scene", &lanecast::python::scene_from_file, "path"_a, "quadratic"_a = "stable",
          "precisions"_a = "both",
          "A scene file (the JSON format of `lanecast render --scene`; path a str or os.PathLike such as "
          "pathlib.Path) or a built-in scene name ('chapter3-opener', ...). Its view plane and camera "
          "are the defaults of render and camera_rays. Raises ValueError with the loader's message.");
    lanecast::python::bind_render(m);
    lanecast::python::bind_camera_rays(m);
}
