#pragma once
/// \file rgb_color.hpp
/// The chapter's RGBColor (sec. 3.5): float components, as in the book, whatever `Real` is.
#include <cmath>

namespace scalar_ref {

/// An RGB colour with float components; (r, g, b) ∈ [0, 1]³ is displayable, larger is
/// out of gamut (see World::display_pixel). Black by default.
struct RGBColor {
    float r = 0, g = 0, b = 0;  ///< red, green, blue

    /// Black.
    constexpr RGBColor() = default;
    /// Grey (c, c, c).
    constexpr explicit RGBColor(float c) : r(c), g(c), b(c) {}
    /// (r, g, b).
    constexpr RGBColor(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}

    /// Component-wise sum.
    [[nodiscard]] constexpr RGBColor operator+(const RGBColor& c) const { return {r + c.r, g + c.g, b + c.b}; }
    /// Component-wise accumulate.
    constexpr RGBColor& operator+=(const RGBColor& c) { r += c.r; g += c.g; b += c.b; return *this; }
    /// Colour times scalar.
    [[nodiscard]] constexpr RGBColor operator*(float a) const { return {r * a, g * a, b * a}; }
    /// Colour over scalar: each component divided by `a`.
    [[nodiscard]] constexpr RGBColor operator/(float a) const { return {r / a, g / a, b / a}; }
    /// Component-wise product (colour mixing).
    [[nodiscard]] constexpr RGBColor operator*(const RGBColor& c) const { return {r * c.r, g * c.g, b * c.b}; }
    /// Exact component-wise equality.
    [[nodiscard]] constexpr bool operator==(const RGBColor& c) const { return r == c.r && g == c.g && b == c.b; }
    /// Each component raised to the power p (std::pow in float), for gamma correction.
    [[nodiscard]] RGBColor powc(float p) const { return {std::pow(r, p), std::pow(g, p), std::pow(b, p)}; }
};

/// Scalar times colour.
[[nodiscard]] constexpr RGBColor operator*(float a, const RGBColor& c) { return {a * c.r, a * c.g, a * c.b}; }

inline constexpr RGBColor black{0.0f};           ///< (0, 0, 0), the default background
inline constexpr RGBColor white{1.0f};           ///< (1, 1, 1)
inline constexpr RGBColor red{1.0f, 0.0f, 0.0f};  ///< (1, 0, 0), SingleSphere's hit colour

}  // namespace scalar_ref
