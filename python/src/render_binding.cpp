// lanecast.render: the kernel's render_image through a scene's view plane, as an (H, W, 3)
// uint8 array (docs/design.md §10, §16).
#include "names.hpp"
#include "py_scene.hpp"
#include "render_binding.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace lanecast::python {
namespace {

namespace py = pybind11;

/// A pinhole camera from a dict {"eye", "look_at", "up": 3 numbers; "distance", "zoom":
/// numbers}, every key optional (PinholeCamera's defaults). ValueError names the bad key.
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
    if (const std::string why = check_camera(camera); !why.empty()) throw py::value_error(why);
    return camera;
}

py::array_t<std::uint8_t> render_array(const PyScene& self, std::optional<int> hres, std::optional<int> vres,
                                       std::optional<double> pixel_size, std::optional<double> gamma,
                                       std::optional<double> zw, const std::string& tracer, const std::string& tone,
                                       const std::string& precision, int threads, bool binning,
                                       std::optional<py::dict> camera) {
    ViewPlane view = self.view;
    view.hres = hres.value_or(view.hres);
    view.vres = vres.value_or(view.vres);
    view.pixel_size = pixel_size.value_or(view.pixel_size);
    view.gamma = gamma.value_or(view.gamma);
    view.zw = zw.value_or(view.zw);
    if (std::string why = check_threads(threads); !why.empty()) throw py::value_error(why);
    RenderOptions options;
    options.precision = to_precision(precision);
    options.tracer = to_tracer(tracer);
    options.threads = threads;
    options.binning = binning;
    if (camera) options.camera = pinhole_from(*camera);
    const ToneMap tone_map = to_tone(tone);

    Image8 image;
    Status status;
    {
        py::gil_scoped_release release;
        status = render_image(image, self.scene, view, options, tone_map);
    }
    if (status != Status::ok) {
        // render() checks the same admission rules first and says what is wrong. Memory, or
        // threads, that cannot be had is a MemoryError; a bad argument a ValueError.
        const auto failed = render(self.scene, view, options);
        const std::string why = failed ? std::string(to_string(status)) : failed.error();
        if (status != Status::out_of_memory) throw py::value_error(why);
        PyErr_SetString(PyExc_MemoryError, why.c_str());
        throw py::error_already_set();
    }
    py::array_t<std::uint8_t> out({py::ssize_t{image.height}, py::ssize_t{image.width}, py::ssize_t{3}});
    std::memcpy(out.mutable_data(), image.rgb.data(), image.rgb.size());
    return out;
}

}  // namespace

void bind_render(py::module_& m) {
    using namespace pybind11::literals;
    m.def("render", &render_array, "scene"_a, "hres"_a = py::none(), "vres"_a = py::none(),
          "pixel_size"_a = py::none(), "gamma"_a = py::none(), "zw"_a = py::none(), "tracer"_a = "colour",
          "tone"_a = "max-to-one", "precision"_a = "float", "threads"_a = 0, "binning"_a = true,
          "camera"_a = py::none(),
          R"(Renders the scene through its view plane (the scene file's, else 200x200, pixel size 1,
gamma 1, zw 100; each keyword overrides one field) to an (vres, hres, 3) uint8 array, rows top to
bottom as `lanecast render` writes its PNG. tracer: "colour", "depth", "normal" or "id"; tone:
"max-to-one" or "clamp"; threads: 0 = all cores (those that can be started), else exactly that
many, at most lanecast.MAX_THREADS (ValueError beyond; MemoryError when they cannot be started). camera: None (the orthographic view plane) or a
pinhole camera dict(eye=(0, 0, 500), look_at=(0, 0, 0), up=(0, 1, 0), distance=400, zoom=1), any
key omitted taking that default. The GIL is released while rendering.)");
}

}  // namespace lanecast::python
