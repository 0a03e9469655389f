#pragma once
/// \file camera_arg.hpp
/// The view arguments of render and camera_rays — the view plane's fields and `camera=` — and a
/// camera as a Python dict (docs/design.md §16).
#include <lanecast/render.hpp>

#include <pybind11/pybind11.h>

#include <optional>

namespace lanecast::python {

/// `view` with each field given replacing its value (None keeps it).
[[nodiscard]] ViewPlane view_arg(ViewPlane view, std::optional<int> hres, std::optional<int> vres,
                                 std::optional<double> pixel_size, std::optional<double> gamma, std::optional<double> zw);

/// None: `scene_camera` (a scene file's camera, else orthographic); "orthographic"; "pinhole"
/// (PinholeCamera's defaults); or a pinhole dict {"eye", "look_at", "up": 3 numbers;
/// "distance", "zoom": numbers}, every key optional (PinholeCamera's defaults). ValueError
/// names the bad key or value, or gives check_camera's message.
[[nodiscard]] Camera camera_arg(pybind11::handle camera, const Camera& scene_camera);

/// None for the orthographic camera, else the pinhole dict camera_arg reads back exactly.
[[nodiscard]] pybind11::object camera_object(const Camera& camera);

}  // namespace lanecast::python
