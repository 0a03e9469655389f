#pragma once
/// \file tone_map.hpp
/// The two tone-mapping operators of the chapter's skeleton program (sec. 3.8, 14.9).
#include <scalar_ref/rgb_color.hpp>

#include <algorithm>

namespace scalar_ref {

/// How World::display_pixel brings a colour into [0, 1]³ before gamma.
enum class ToneMap {
    max_to_one,       ///< if the largest component exceeds 1, divide all by it (default)
    clamp_to_colour,  ///< if any component exceeds 1, show pure red (1, 0, 0)
};

/// Skeleton's World::max_to_one: c / max(r, g, b) when that maximum is > 1, else c.
[[nodiscard]] inline RGBColor max_to_one(const RGBColor& c) {
    const float max_value = std::max(c.r, std::max(c.g, c.b));
    return max_value > 1.0f ? c / max_value : c;
}

/// Skeleton's World::clamp_to_color: red when any component is > 1, else c.
[[nodiscard]] inline RGBColor clamp_to_colour(const RGBColor& c) {
    return (c.r > 1.0f || c.g > 1.0f || c.b > 1.0f) ? red : c;
}

/// Applies the chosen operator.
[[nodiscard]] inline RGBColor tone_map(const RGBColor& c, ToneMap op) {
    return op == ToneMap::clamp_to_colour ? clamp_to_colour(c) : max_to_one(c);
}

}  // namespace scalar_ref
