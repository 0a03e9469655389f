#pragma once
/// \file render_binding.hpp
/// lanecast.render and lanecast.camera_rays (docs/design.md §16).
#include <pybind11/pybind11.h>

namespace lanecast::python {

/// Adds `render(scene, hres=None, vres=None, pixel_size=None, gamma=None, zw=None,
/// tracer="colour", tone="max-to-one", precision="float", threads=0, binning=True,
/// camera=None, outputs=None)` to `m`.
void bind_render(pybind11::module_& m);

/// Adds `camera_rays(scene=None, hres=None, vres=None, pixel_size=None, zw=None, camera=None,
/// precision="float")` to `m` (camera_rays.cpp).
void bind_camera_rays(pybind11::module_& m);

}  // namespace lanecast::python
