// The display pipeline of sec. 3.8: tone mapping, gamma correction, integer mapping.
#include "display_map.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <cmath>

namespace lanecast {

namespace {

Color tone_map(Color c, ToneMap tone) {
    const float m = std::max(c.r, std::max(c.g, c.b));
    if (m <= 1.0f) return c;
    if (tone == ToneMap::clamp_to_colour) return {1, 0, 0};  // out of gamut shows as red
    return {c.r / m, c.g / m, c.b / m};
}

// (int)(255 c), as the book's skeleton maps [0, 1] to [0, 255].
std::uint8_t to_byte(float c) { return std::uint8_t(std::clamp(int(c * 255.0f), 0, 255)); }

}  // namespace

namespace detail {
std::array<std::uint8_t, 3> display_bytes(Color c, double gamma, ToneMap tone) {
    Color v = tone_map(c, tone);
    if (gamma != 1.0) {
        const auto inv_gamma = float(1.0 / gamma);
        v = {std::pow(v.r, inv_gamma), std::pow(v.g, inv_gamma), std::pow(v.b, inv_gamma)};
    }
    return {to_byte(v.r), to_byte(v.g), to_byte(v.b)};
}
std::vector<std::uint8_t> display_palette(const std::vector<Color>& palette, double gamma, ToneMap tone) {
    std::vector<std::uint8_t> out(4 * palette.size());
    for (std::size_t i = 0; i < palette.size(); ++i) {
        const auto b = display_bytes(palette[i], gamma, tone);
        std::copy(b.begin(), b.end(), out.begin() + std::ptrdiff_t(4 * i));
    }
    return out;
}

}  // namespace detail

Image8 display(const Frame& f, double gamma, ToneMap tone) {
    Image8 img{f.hres, f.vres, std::vector<std::uint8_t>(std::size_t(f.hres) * std::size_t(f.vres) * 3)};
    auto map = [&](Color c) { return detail::display_bytes(c, gamma, tone); };
    // Flat-coloured images are runs of equal colours: map a colour once per run.
    Color last = f.rgb.empty() ? Color{} : f.rgb[0];
    std::array<std::uint8_t, 3> bytes = map(last);
    for (int r = 0; r < f.vres; ++r) {
        const Color* src = f.rgb.data() + std::size_t(r) * std::size_t(f.hres);
        std::uint8_t* dst = img.rgb.data() + std::size_t(f.vres - 1 - r) * std::size_t(f.hres) * 3;
        for (int c = 0; c < f.hres; ++c) {
            if (!(src[c] == last)) last = src[c], bytes = map(last);
            std::memcpy(dst + 3 * c, bytes.data(), 3);
        }
    }
    return img;
}

}  // namespace lanecast
