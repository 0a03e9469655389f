#pragma once
/// \file vec3.hpp
/// Plain value types of scene descriptions: points, vectors and colours.

namespace lanecast {

/// A point or vector in world space (scene descriptions are given in double).
struct Vec3 {
    double x = 0, y = 0, z = 0;
};

/// A linear RGB colour, components >= 0 (the chapter's RGBColor, float as in the book).
struct Color {
    float r = 0, g = 0, b = 0;
    friend bool operator==(const Color&, const Color&) = default;
};

}  // namespace lanecast
