// Scene.intersect and Scene.occluded: the kernel's in-place stream API on the caller's arrays,
// cast in interruptible chunks with the GIL released (docs/design.md §16).
#include "names.hpp"
#include "parallel_cast.hpp"
#include "py_scene.hpp"
#include "query_args.hpp"
#include "ray_inputs.hpp"

#include <pybind11/numpy.h>

#include <string>

namespace lanecast::python {
namespace {

template <class T>
py::tuple intersect_as(const PyScene& self, py::handle origins, py::handle directions, py::handle tmin,
                       py::handle tmax, unsigned threads) {
    const RayInputs<T> in = ray_inputs<T>(origins, directions, tmin, tmax);
    const auto count = static_cast<py::ssize_t>(in.stream.count);
    py::array_t<std::int32_t> ids(count);
    py::array_t<T> t(count);
    HitStream<T> hits{t.mutable_data(), ids.mutable_data()};
    const Status status = cast_in_chunks(in.stream.count, threads, [&](std::size_t begin, std::size_t end) {
        HitStream<T> part = hits;
        part.t += begin, part.id += begin;
        return self.scene.intersect(slice(in.stream, begin, end), part);
    });
    if (status != Status::ok) raise_status(status, sizeof(T) == sizeof(float));
    return py::make_tuple(ids, t);
}

template <class T>
py::array occluded_as(const PyScene& self, py::handle origins, py::handle directions, py::handle tmin,
                      py::handle tmax, unsigned threads) {
    const RayInputs<T> in = ray_inputs<T>(origins, directions, tmin, tmax);
    py::array_t<bool> out(static_cast<py::ssize_t>(in.stream.count));
    static_assert(sizeof(bool) == sizeof(std::uint8_t));
    auto* bytes = reinterpret_cast<std::uint8_t*>(out.mutable_data());
    const Status status = cast_in_chunks(in.stream.count, threads, [&](std::size_t begin, std::size_t end) {
        return self.scene.occluded(slice(in.stream, begin, end), bytes + begin);
    });
    if (status != Status::ok) raise_status(status, sizeof(T) == sizeof(float));
    return out;
}

}  // namespace

void bind_scene(py::module_& m) {
    using namespace pybind11::literals;
    py::class_<PyScene> scene(m, "Scene", R"(An immutable scene of spheres and planes (docs/design.md §16).

Scene(spheres, planes=None, colors=None, epsilon=1e-6, quadratic="stable", precisions="both")
spheres: (N, 4) cx, cy, cz, r; planes: (M, 6) px, py, pz, nx, ny, nz; colors: (N + M, 3)
(default white). Object ids: spheres 0..N-1, then planes N..N+M-1. quadratic: "stable" or
"textbook"; precisions: "both", "float" or "double". Raises ValueError on a wrong shape or
dtype, or with the kernel's validation message. Scenes pickle (by their objects and settings).)");
    scene.def(py::init(&scene_from_arrays), "spheres"_a, "planes"_a = py::none(), "colors"_a = py::none(),
             "epsilon"_a = 1e-6, "quadratic"_a = "stable", "precisions"_a = "both")
        .def(
            "intersect",
            [](const PyScene& self, py::handle o, py::handle d, py::handle tmin, py::handle tmax,
               const std::string& precision, int threads) -> py::tuple {
                const unsigned n = thread_count(threads);
                return to_precision(precision) == Precision::f32 ? intersect_as<float>(self, o, d, tmin, tmax, n)
                                                                 : intersect_as<double>(self, o, d, tmin, tmax, n);
            },
            "origins"_a, "directions"_a, "tmin"_a = py::none(), "tmax"_a = py::none(), "precision"_a = "float",
            "threads"_a = 0,
            R"(Nearest hit of each ray: (ids, t), int32 and float32 (precision="float") or float64
(precision="double") arrays of shape (R,); -1 and inf on a miss.

origins, directions: (R, 3) arrays. Arrays already of the query's dtype are read in place (C-contiguous
rows, or rows of a wider array such as rays[:, :3] and rays[:, 3:] of an (R, 6) array); other real
dtypes are converted first (a copy: float64 rays in a float query are rounded to nearest float).
tmin, tmax: None (the scene's epsilon, +inf), a scalar or an (R,) array; a root counts only if
tmin < t < tmax. threads: split the rays over this many threads, 0 (all cores, the default) to
lanecast.MAX_THREADS; the answers do not depend on it.

The GIL is released while rays are cast, in chunks of 16384 rays; between chunks the calling thread
runs Python's signal handlers, so Ctrl-C raises KeyboardInterrupt within about one chunk's time. The
call then returns nothing: its inputs are only read and the partly written results are dropped.)")
        .def(
            "occluded",
            [](const PyScene& self, py::handle o, py::handle d, py::handle tmin, py::handle tmax,
               const std::string& precision, int threads) -> py::array {
                const unsigned n = thread_count(threads);
                return to_precision(precision) == Precision::f32 ? occluded_as<float>(self, o, d, tmin, tmax, n)
                                                                 : occluded_as<double>(self, o, d, tmin, tmax, n);
            },
            "origins"_a, "directions"_a, "tmin"_a = py::none(), "tmax"_a = py::none(), "precision"_a = "float",
            "threads"_a = 0,
            "Whether each ray hits anything with tmin < t < tmax: a bool array of shape (R,). Arguments, "
            "threads and Ctrl-C (KeyboardInterrupt, nothing returned) as intersect.")
        .def("describe", [](const PyScene& self) { return self.scene.describe(); },
             "The kernel variant chosen at build time, e.g. 'isa=avx512 quadratic=stable objects=35 ...'.")
        .def("__len__", [](const PyScene& self) { return self.scene.size(); }, "The number of objects.")
        .def_property_readonly("sphere_count", [](const PyScene& self) { return self.scene.sphere_count(); },
                               "The number of spheres (ids 0..sphere_count-1).")
        .def_property_readonly("plane_count", [](const PyScene& self) { return self.scene.plane_count(); },
                               "The number of planes (ids after the spheres').")
        .def_property_readonly("epsilon", [](const PyScene& self) { return self.scene.epsilon(); },
                               "The default tmin of every query (Scene's epsilon=).")
        .def_property_readonly("name", [](const PyScene& self) { return self.name; },
                               "The scene file's name, or 'arrays'.")
        .def("__repr__", [](const PyScene& self) {
            return "<lanecast.Scene '" + self.name + "': " + std::to_string(self.scene.sphere_count()) +
                   " spheres, " + std::to_string(self.scene.plane_count()) + " planes>";
        });
    bind_cast_rays(scene, m);
    bind_pickle(scene);
}

}  // namespace lanecast::python
