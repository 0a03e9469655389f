#pragma once
/// \file render_binding.hpp
/// lanecast.render (docs/design.md §16).
#include <pybind11/pybind11.h>

namespace lanecast::python {

/// Adds `render(scene, hres=None, vres=None, pixel_size=None, gamma=None, zw=None,
/// tracer="colour", tone="max-to-one", precision="float", threads=0, binning=True,
/// camera=None)` to `m`.
void bind_render(pybind11::module_& m);

}  // namespace lanecast::python
