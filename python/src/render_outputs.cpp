#include "render_outputs.hpp"

#include <pybind11/numpy.h>

#include <algorithm>
#include <cstring>

namespace lanecast::python {
namespace {

namespace py = pybind11;

/// `values` (row 0 = bottom) as a (vres, hres) array of U, rows flipped to top first.
template <class U, class V>
py::array_t<U> flipped(const std::vector<V>& values, int hres, int vres) {
    py::array_t<U> out({py::ssize_t{vres}, py::ssize_t{hres}});
    U* p = out.mutable_data();
    for (int r = 0; r < vres; ++r) {
        const V* row = values.data() + std::size_t(vres - 1 - r) * std::size_t(hres);
        std::transform(row, row + hres, p + std::size_t(r) * std::size_t(hres), [](V v) { return static_cast<U>(v); });
    }
    return out;
}

}  // namespace

std::vector<std::string> output_names(py::handle outputs) {
    const char* usage = "outputs: expected a sequence of names from 'rgb', 'ids', 't', e.g. ('rgb', 'ids', 't')";
    if (py::isinstance<py::str>(outputs) || !py::isinstance<py::sequence>(outputs)) throw py::value_error(usage);
    std::vector<std::string> names;
    for (const py::handle item : outputs) {
        if (!py::isinstance<py::str>(item)) throw py::value_error(usage);
        const auto name = item.cast<std::string>();
        if (name != "rgb" && name != "ids" && name != "t")
            throw py::value_error("outputs: unknown name '" + name + "' (expected 'rgb', 'ids' or 't')");
        if (std::find(names.begin(), names.end(), name) != names.end())
            throw py::value_error("outputs: '" + name + "' given twice");
        names.push_back(name);
    }
    if (names.empty()) throw py::value_error(usage);
    return names;
}

py::dict frame_outputs(const Frame& frame, const std::vector<std::string>& names, double gamma, ToneMap tone,
                       int threads, bool f32) {
    py::dict out;
    for (const std::string& name : names) {
        if (name == "ids") {
            out["ids"] = flipped<std::int32_t>(frame.id, frame.hres, frame.vres);
        } else if (name == "t") {
            out["t"] = f32 ? py::array(flipped<float>(frame.t, frame.hres, frame.vres))
                           : py::array(flipped<double>(frame.t, frame.hres, frame.vres));
        } else {
            const Image8 image = display(frame, gamma, tone, threads);
            py::array_t<std::uint8_t> rgb({py::ssize_t{image.height}, py::ssize_t{image.width}, py::ssize_t{3}});
            std::memcpy(rgb.mutable_data(), image.rgb.data(), image.rgb.size());
            out["rgb"] = rgb;
        }
    }
    return out;
}

}  // namespace lanecast::python
