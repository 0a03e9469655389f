#pragma once
/// \file render_hits.hpp
/// `render --hits`: each pixel's nearest hit (docs/design.md §11), bottom row first and left to
/// right, as CSV `id,t` lines or as an npy array of shape (vres, hres) of (id '<i4', t) records,
/// t '<f4' for a float render and '<f8' for a double one: row 0 is the bottom row, so
/// `a.ravel()` is the CSV's order and `a[::-1]` the PNG's.
#include "formats.hpp"

#include <lanecast/render.hpp>
#include <lanecast/scenefile/output.hpp>

namespace lanecast::cli {

/// Writes the hits of `frame` to `out` in `format`; `single` for a float render. Errors are
/// one line naming the file, running out of memory included.
[[nodiscard]] scenefile::Error write_hits(scenefile::Output& out, Format format, const Frame& frame, bool single);

}  // namespace lanecast::cli
