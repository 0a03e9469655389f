#include "camera_arg.hpp"

#include <pybind11/stl.h>

#include <string>
#include <vector>

namespace lanecast::python {
namespace {

namespace py = pybind11;

Camera pinhole_from(const py::dict& spec) {
    Camera camera;
    camera.projection = Projection::pinhole;
    PinholeCamera& p = camera.pinhole;
    for (const auto& [key_object, value] : spec) {
        const std::string key = py::str(key_object);
        auto vec = [&](Vec3& out) {
            const auto v = py::cast<std::vector<double>>(value);
            if (v.size() != 3) throw py::value_error("camera: " + key + ": expected 3 numbers");
            out = {v[0], v[1], v[2]};
        };
        if (key == "eye") vec(p.eye);
        else if (key == "look_at") vec(p.look_at);
        else if (key == "up") vec(p.up);
        else if (key == "distance") p.distance = py::cast<double>(value);
        else if (key == "zoom") p.zoom = py::cast<double>(value);
        else throw py::value_error("camera: unknown key '" + key + "' (eye, look_at, up, distance, zoom)");
    }
    return camera;
}

py::tuple triple(const Vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

}  // namespace

ViewPlane view_arg(ViewPlane view, std::optional<int> hres, std::optional<int> vres, std::optional<double> pixel_size,
                   std::optional<double> gamma, std::optional<double> zw) {
    view.hres = hres.value_or(view.hres);
    view.vres = vres.value_or(view.vres);
    view.pixel_size = pixel_size.value_or(view.pixel_size);
    view.gamma = gamma.value_or(view.gamma);
    view.zw = zw.value_or(view.zw);
    return view;
}

Camera camera_arg(py::handle camera, const Camera& scene_camera) {
    Camera c = scene_camera;
    if (py::isinstance<py::dict>(camera)) c = pinhole_from(py::reinterpret_borrow<py::dict>(camera));
    else if (py::isinstance<py::str>(camera) && camera.cast<std::string>() == "orthographic") c = Camera{};
    else if (py::isinstance<py::str>(camera) && camera.cast<std::string>() == "pinhole") c = pinhole_from(py::dict());
    else if (!camera.is_none())
        throw py::value_error("camera: expected None (the scene's camera), 'orthographic', 'pinhole' or a pinhole dict, got " +
                              py::repr(camera).cast<std::string>());
    if (const std::string why = check_camera(c); !why.empty()) throw py::value_error(why);
    return c;
}

py::object camera_object(const Camera& camera) {
    if (camera.projection != Projection::pinhole) return py::none();
    const PinholeCamera& p = camera.pinhole;
    return py::dict(py::arg("eye") = triple(p.eye), py::arg("look_at") = triple(p.look_at), py::arg("up") = triple(p.up),
                    py::arg("distance") = p.distance, py::arg("zoom") = p.zoom);
}

}  // namespace lanecast::python
