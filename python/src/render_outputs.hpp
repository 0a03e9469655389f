#pragma once
/// \file render_outputs.hpp
/// The per-pixel buffers `render(..., outputs=...)` returns (docs/design.md §16), rows top to
/// bottom like the image.
#include <lanecast/render.hpp>

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace lanecast::python {

/// `outputs` as a list of names, each one of "rgb", "ids", "t", at least one and none twice.
/// ValueError("outputs: ...") otherwise.
[[nodiscard]] std::vector<std::string> output_names(pybind11::handle outputs);

/// A dict of the named buffers of `frame`: "rgb" (vres, hres, 3) uint8 as display() maps it
/// (the bytes render_image writes), "ids" (vres, hres) int32 (-1 on a miss), "t" (vres, hres)
/// float32 (`f32`: exact, the frame holds float t widened) or float64 (inf on a miss).
[[nodiscard]] pybind11::dict frame_outputs(const Frame& frame, const std::vector<std::string>& names, double gamma,
                                           ToneMap tone, int threads, bool f32);

}  // namespace lanecast::python
