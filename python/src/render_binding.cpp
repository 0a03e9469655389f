// lanecast.render: the kernel's render_image (or render_into, for the id and t buffers) through a
// scene's view, interruptibly (docs/design.md §10, §16).
#include "camera_arg.hpp"
#include "names.hpp"
#include "py_scene.hpp"
#include "render_binding.hpp"
#include "render_outputs.hpp"
#include "signals.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <optional>
#include <string>

namespace lanecast::python {
namespace {

namespace py = pybind11;

/// The exception for a failed render: render() checks the same admission rules first and says
/// what is wrong. Memory, or threads, that cannot be had is a MemoryError; a bad argument a ValueError.
[[noreturn]] void raise_render_failure(Status status, const PyScene& self, const ViewPlane& view,
                                       const RenderOptions& options) {
    const auto failed = render(self.scene, view, options);
    const std::string why = failed ? std::string(to_string(status)) : failed.error();
    if (status != Status::out_of_memory) throw py::value_error(why);
    PyErr_SetString(PyExc_MemoryError, why.c_str());
    throw py::error_already_set();
}

py::object render_py(const PyScene& self, std::optional<int> hres, std::optional<int> vres,
                     std::optional<double> pixel_size, std::optional<double> gamma, std::optional<double> zw,
                     const std::string& tracer, const std::string& tone, const std::string& precision, int threads,
                     bool binning, py::handle camera, py::handle outputs) {
    const ViewPlane view = view_arg(self.view, hres, vres, pixel_size, gamma, zw);
    if (std::string why = check_threads(threads); !why.empty()) throw py::value_error(why);
    RenderOptions options;
    options.precision = to_precision(precision);
    options.tracer = to_tracer(tracer);
    options.threads = threads;
    options.binning = binning;
    options.camera = camera_arg(camera, self.camera);
    const ToneMap tone_map = to_tone(tone);
    const auto names = outputs.is_none() ? std::vector<std::string>{} : output_names(outputs);

    if (names.empty()) {
        Image8 image;
        const Status status = run_interruptibly([&](const std::atomic<bool>& stop) {
            RenderOptions o = options;
            o.stop = &stop;
            return render_image(image, self.scene, view, o, tone_map);
        });
        if (status != Status::ok) raise_render_failure(status, self, view, options);
        py::array_t<std::uint8_t> out({py::ssize_t{image.height}, py::ssize_t{image.width}, py::ssize_t{3}});
        std::memcpy(out.mutable_data(), image.rgb.data(), image.rgb.size());
        return out;
    }
    Frame frame;
    const Status status = run_interruptibly([&](const std::atomic<bool>& stop) {
        RenderOptions o = options;
        o.stop = &stop;
        return render_into(frame, self.scene, view, o);
    });
    if (status != Status::ok) raise_render_failure(status, self, view, options);
    return frame_outputs(frame, names, view.gamma, tone_map, threads, options.precision == Precision::f32);
}

}  // namespace

void bind_render(py::module_& m) {
    using namespace pybind11::literals;
    m.def("render", &render_py, "scene"_a, "hres"_a = py::none(), "vres"_a = py::none(), "pixel_size"_a = py::none(),
          "gamma"_a = py::none(), "zw"_a = py::none(), "tracer"_a = "colour", "tone"_a = "max-to-one",
          "precision"_a = "float", "threads"_a = 0, "binning"_a = true, "camera"_a = py::none(),
          "outputs"_a = py::none(),
          R"(Renders the scene through its view plane (the scene file's, else 200x200, pixel size 1,
gamma 1, zw 100; each keyword overrides one field) and its camera to an (vres, hres, 3) uint8 array,
rows top to bottom as `lanecast render` writes its PNG.

tracer: "colour", "depth", "normal" or "id"; tone: "max-to-one" or "clamp"; threads: 0 = all cores
(those that can be started, the default), else exactly that many, at most lanecast.MAX_THREADS
(ValueError beyond; MemoryError when they cannot be started). camera: None (the scene's camera: a
scene file's "camera", else orthographic), "orthographic" (the view plane's rays along -z from
z = zw), "pinhole" or a pinhole camera dict(eye=(0, 0, 500), look_at=(0, 0, 0), up=(0, 1, 0),
distance=400, zoom=1), any key omitted taking that default.

outputs: None (the image alone), or a sequence of names from "rgb", "ids", "t": then a dict of those
buffers, rows top to bottom like the image: "rgb" the image, "ids" (vres, hres) int32 object ids
(-1 on a miss), "t" (vres, hres) float32 (precision="float") or float64 ray parameters (inf on a
miss). Pixel [i, j] is the ray camera_rays(...)[i, j].

The GIL is released while rendering, and the calling thread runs Python's signal handlers every
20 ms: Ctrl-C stops the render within a few milliseconds after that (the rows of tiles being cast
are finished) and raises KeyboardInterrupt; nothing is returned and no caller array is written.)");
}

}  // namespace lanecast::python
