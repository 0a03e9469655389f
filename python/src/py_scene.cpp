#include "py_scene.hpp"

#include "arrays.hpp"
#include "names.hpp"
#include "paths.hpp"

#include <scenefile/builtin_scenes.hpp>
#include <scenefile/scene_file.hpp>

#include <vector>

namespace lanecast::python {
namespace {

/// `object` as (R, width) values of T, or an empty (0, width) array for None.
template <class T>
py::array_t<T> rows_or_empty(py::handle object, const char* argument, py::ssize_t width) {
    if (object.is_none()) return py::array_t<T>(std::vector<py::ssize_t>{0, width});
    py::array_t<T> a = real_array<T>(object, argument);
    require_rows(a, argument, width);
    return a;
}

}  // namespace

PyScene scene_from_arrays(py::handle spheres, py::handle planes, py::handle colors, double epsilon,
                          const std::string& quadratic, const std::string& precisions) {
    const auto s_array = rows_or_empty<double>(spheres, "spheres", 4);
    const auto p_array = rows_or_empty<double>(planes, "planes", 6);
    const auto s = s_array.unchecked<2>();
    const auto p = p_array.unchecked<2>();
    const py::ssize_t n = s.shape(0), m = p.shape(0);
    const bool has_colors = !colors.is_none();
    // Colours are floats in the kernel: numpy rounds them (defined for every value).
    const auto c_array = rows_or_empty<float>(colors, "colors", 3);
    if (has_colors && c_array.shape(0) != n + m) {
        throw py::value_error("colors: expected one row per object, shape (" + std::to_string(n + m) +
                              ", 3), got shape " + shape_text(c_array));
    }
    const auto c = c_array.unchecked<2>();
    auto color = [&](py::ssize_t id) { return has_colors ? Color{c(id, 0), c(id, 1), c(id, 2)} : Color{1, 1, 1}; };

    SceneBuilder builder;
    builder.epsilon(epsilon).quadratic(to_quadratic(quadratic));
    for (py::ssize_t i = 0; i < n; ++i) builder.add(SphereDesc{{s(i, 0), s(i, 1), s(i, 2)}, s(i, 3), color(i)});
    for (py::ssize_t i = 0; i < m; ++i)
        builder.add(PlaneDesc{{p(i, 0), p(i, 1), p(i, 2)}, {p(i, 3), p(i, 4), p(i, 5)}, color(n + i)});
    auto built = builder.build(to_precisions(precisions));
    if (!built) throw py::value_error(built.error());
    const auto given = builder.planes();
    return PyScene{std::move(built).value(), ViewPlane{}, "arrays", Camera{}, {given.begin(), given.end()}};
}

PyScene scene_from_file(py::handle path, const std::string& quadratic, const std::string& precisions) {
    const Quadratic q = to_quadratic(quadratic);
    const Precisions p = to_precisions(precisions);
    auto desc = scenefile::load_scene(path_text(path, "path"));
    if (!desc) throw py::value_error(desc.error());
    auto built = scenefile::build_scene(*desc, p, q);
    if (!built) throw py::value_error(built.error());
    const auto given = desc->builder.planes();
    return PyScene{std::move(built).value(), desc->view, desc->name, desc->camera, {given.begin(), given.end()}};
}

std::string quadratic_name(const Scene& scene) {
    return scene.quadratic() == Quadratic::textbook ? "textbook" : "stable";
}

std::string precisions_name(const Scene& scene) {
    if (!scene.supports_double()) return "float";
    return scene.supports_float() ? "both" : "double";
}

}  // namespace lanecast::python
