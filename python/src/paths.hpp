#pragma once
/// \file paths.hpp
/// Path arguments (docs/design.md §16): a str, bytes or os.PathLike (pathlib.Path), as open() takes.
#include <pybind11/pybind11.h>

#include <string>

namespace lanecast::python {

/// `path` through os.fsdecode; ValueError("ARG: expected a str or os.PathLike, got int") otherwise.
[[nodiscard]] std::string path_text(pybind11::handle path, const char* argument);

}  // namespace lanecast::python
