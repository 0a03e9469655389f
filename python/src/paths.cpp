#include "paths.hpp"

namespace lanecast::python {

std::string path_text(pybind11::handle path, const char* argument) {
    namespace py = pybind11;
    const py::object os = py::module_::import("os");
    if (!py::isinstance<py::str>(path) && !py::isinstance<py::bytes>(path) &&
        !py::isinstance(path, os.attr("PathLike"))) {
        throw py::value_error(std::string(argument) + ": expected a str or os.PathLike, got " +
                              py::str(py::type::of(path).attr("__name__")).cast<std::string>());
    }
    return os.attr("fsdecode")(path).cast<std::string>();
}

}  // namespace lanecast::python
