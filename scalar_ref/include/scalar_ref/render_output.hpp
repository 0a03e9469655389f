#pragma once
/// \file render_output.hpp
/// What World::render_scene produces: per-pixel hit records and the displayed 8-bit image.
#include <scalar_ref/rgb_color.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace scalar_ref {

/// id, t and color have hres·vres entries, index row·hres + column with row 0 the BOTTOM
/// row (the chapter's order, same as lanecast::Frame). rgb8 has 3·hres·vres bytes, rows TOP
/// to bottom (PNG order), 3 bytes (r, g, b) per pixel.
template <class Real>
struct RenderOutput {
    int hres = 0;                    ///< columns
    int vres = 0;                    ///< rows
    std::vector<int> id;             ///< object id of the pixel's hit, −1 on a miss
    std::vector<Real> t;             ///< t of the pixel's hit, +inf on a miss
    std::vector<RGBColor> color;     ///< tracer output, before tone mapping
    std::vector<std::uint8_t> rgb8;  ///< display_pixel output

    /// Index of pixel (row, column) in id, t and color (row 0 = bottom).
    [[nodiscard]] std::size_t index(int row, int column) const {
        return static_cast<std::size_t>(row) * static_cast<std::size_t>(hres) + static_cast<std::size_t>(column);
    }
    /// Byte offset of pixel (row, column)'s red component in rgb8 (row 0 = bottom).
    [[nodiscard]] std::size_t rgb8_offset(int row, int column) const {
        return 3 * (static_cast<std::size_t>(vres - 1 - row) * static_cast<std::size_t>(hres) + static_cast<std::size_t>(column));
    }
};

}  // namespace scalar_ref
