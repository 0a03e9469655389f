// Scene pickles by its objects and settings (docs/design.md §16), so that Dask and
// multiprocessing can ship it: the state holds every value the scene was built from, exactly,
// and the unpickled scene is rebuilt from them, giving the same answers bit for bit.
#include "arrays.hpp"
#include "camera_arg.hpp"
#include "names.hpp"
#include "py_scene.hpp"

#include <cstdint>
#include <string>

namespace lanecast::python {
namespace {

/// Bumped when the state's layout changes; older states are refused with a clear message.
constexpr int kStateVersion = 1;

/// (version, spheres (N, 4) float64, planes (M, 6) float64 with the normals as given, colors
/// (N + M, 3) float32 in id order, is_sphere (N + M,) bool, background (r, g, b), epsilon,
/// quadratic, precisions, view (hres, vres, pixel_size, gamma, zw), camera (None or a dict), name).
py::tuple state_of(const PyScene& self) {
    const Scene& s = self.scene;
    const auto n = static_cast<py::ssize_t>(s.size());
    py::array_t<double> spheres({static_cast<py::ssize_t>(s.sphere_count()), py::ssize_t{4}});
    py::array_t<double> planes({static_cast<py::ssize_t>(self.planes.size()), py::ssize_t{6}});
    py::array_t<float> colors({n, py::ssize_t{3}});
    py::array_t<bool> kinds(n);
    auto sp = spheres.mutable_unchecked<2>();
    auto pl = planes.mutable_unchecked<2>();
    auto co = colors.mutable_unchecked<2>();
    auto ki = kinds.mutable_unchecked<1>();
    py::ssize_t k = 0;
    for (py::ssize_t id = 0; id < n; ++id) {
        const int i = static_cast<int>(id);
        const Color c = s.color(i);
        co(id, 0) = c.r, co(id, 1) = c.g, co(id, 2) = c.b;
        ki(id) = s.is_sphere(i);
        if (!ki(id)) continue;
        const SphereDesc d = s.sphere(i);
        sp(k, 0) = d.center.x, sp(k, 1) = d.center.y, sp(k, 2) = d.center.z, sp(k, 3) = d.radius, ++k;
    }
    for (std::size_t j = 0; j < self.planes.size(); ++j) {
        const PlaneDesc& d = self.planes[j];
        const auto r = static_cast<py::ssize_t>(j);
        pl(r, 0) = d.point.x, pl(r, 1) = d.point.y, pl(r, 2) = d.point.z;
        pl(r, 3) = d.normal.x, pl(r, 4) = d.normal.y, pl(r, 5) = d.normal.z;
    }
    const Color bg = s.background();
    const ViewPlane& v = self.view;
    return py::make_tuple(kStateVersion, spheres, planes, colors, kinds, py::make_tuple(bg.r, bg.g, bg.b), s.epsilon(),
                          quadratic_name(s), precisions_name(s),
                          py::make_tuple(v.hres, v.vres, v.pixel_size, v.gamma, v.zw), camera_object(self.camera), self.name);
}

PyScene from_state(const py::tuple& state) {
    if (state.size() != 12 || state[0].cast<int>() != kStateVersion)
        throw py::value_error("Scene.__setstate__: not a lanecast.Scene state of version " + std::to_string(kStateVersion));
    const auto spheres = real_array<double>(state[1], "spheres").unchecked<2>();
    const auto planes = real_array<double>(state[2], "planes").unchecked<2>();
    const auto colors = real_array<float>(state[3], "colors").unchecked<2>();
    const auto kinds = py::array_t<bool>::ensure(state[4]).unchecked<1>();
    const auto bg = state[5].cast<py::tuple>();
    SceneBuilder builder;
    builder.epsilon(state[6].cast<double>()).quadratic(to_quadratic(state[7].cast<std::string>()));
    builder.background(Color{bg[0].cast<float>(), bg[1].cast<float>(), bg[2].cast<float>()});
    py::ssize_t k = 0, j = 0;
    for (py::ssize_t id = 0; id < kinds.shape(0); ++id) {
        const Color c{colors(id, 0), colors(id, 1), colors(id, 2)};
        if (kinds(id)) {
            builder.add(SphereDesc{{spheres(k, 0), spheres(k, 1), spheres(k, 2)}, spheres(k, 3), c}), ++k;
        } else {
            builder.add(PlaneDesc{{planes(j, 0), planes(j, 1), planes(j, 2)}, {planes(j, 3), planes(j, 4), planes(j, 5)}, c});
            ++j;
        }
    }
    auto built = builder.build(to_precisions(state[8].cast<std::string>()));
    if (!built) throw py::value_error(built.error());
    const auto v = state[9].cast<py::tuple>();
    const ViewPlane view{v[0].cast<int>(), v[1].cast<int>(), v[2].cast<double>(), v[3].cast<double>(), v[4].cast<double>()};
    const auto given = builder.planes();
    return PyScene{std::move(built).value(), view, state[11].cast<std::string>(), camera_arg(state[10], Camera{}),
                   {given.begin(), given.end()}};
}

}  // namespace

void bind_pickle(py::class_<PyScene>& scene) {
    scene.def(py::pickle(&state_of, &from_state));
}

}  // namespace lanecast::python
