// The display pipeline of sec. 3.8: tone mapping, gamma correction, integer mapping.
#include <lanecast/render.hpp>

#include <algorithm>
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

Image8 display(const Frame& f, double gamma, ToneMap tone) {
    Image8 img{f.hres, f.vres, std::vector<std::uint8_t>(std::size_t(f.hres) * std::size_t(f.vres) * 3)};
    const auto inv_gamma = float(1.0 / gamma);
    for (int r = 0; r < f.vres; ++r) {
        const std::size_t src = std::size_t(r) * std::size_t(f.hres);
        std::uint8_t* dst = img.rgb.data() + std::size_t(f.vres - 1 - r) * std::size_t(f.hres) * 3;
        for (int c = 0; c < f.hres; ++c) {
            Color v = tone_map(f.rgb[src + std::size_t(c)], tone);
            if (gamma != 1.0) v = {std::pow(v.r, inv_gamma), std::pow(v.g, inv_gamma), std::pow(v.b, inv_gamma)};
            dst[3 * c] = to_byte(v.r), dst[3 * c + 1] = to_byte(v.g), dst[3 * c + 2] = to_byte(v.b);
        }
    }
    return img;
}

}  // namespace lanecast
