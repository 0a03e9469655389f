#pragma once
// The per-colour display mapping of sec. 3.8, shared by display() and render_image().
#include <lanecast/render.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace lanecast::detail {

/// Tone map, gamma (when != 1), then (int)(255 c) per component.
std::array<std::uint8_t, 3> display_bytes(Color c, double gamma, ToneMap tone);

/// display_bytes of every colour, 4 bytes per entry (the 4th is padding for 4-byte stores).
std::vector<std::uint8_t> display_palette(const std::vector<Color>& palette, double gamma, ToneMap tone);

}  // namespace lanecast::detail
