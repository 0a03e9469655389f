// The display pipeline of sec. 3.8: tone mapping, gamma correction, integer mapping.
#include "render/display_map.hpp"
#include "common/thread_team.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <cmath>

#include <omp.h>

namespace lanecast {

namespace {

// Below this many bytes (about 100×100 pixels) a thread team costs more than it saves.
constexpr std::size_t kParallelDisplayFrom = 30000;

Color tone_map(Color c, ToneMap tone) {
    const float m = std::max(c.r, std::max(c.g, c.b));
    if (m <= 1.0f) return c;
    if (tone == ToneMap::clamp_to_colour) return {1, 0, 0};  // out of gamut shows as red
    return {c.r / m, c.g / m, c.b / m};
}

// Three display bytes as the low bytes of a word (little-endian: the first byte is the lowest).
std::uint32_t packed(const std::array<std::uint8_t, 3>& b) {
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16;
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

Image8 display(const Frame& f, double gamma, ToneMap tone, int threads) {
    Image8 img{f.hres, f.vres, std::vector<std::uint8_t>(std::size_t(f.hres) * std::size_t(f.vres) * 3)};
    auto map = [&](Color c) { return detail::display_bytes(c, gamma, tone); };
    // Locals: the byte stores below may alias the frame's and the image's fields.
    const int width = f.hres, rows = width > 0 ? f.vres : 0;
    const Color* rgb = f.rgb.data();
    std::uint8_t* out = img.rgb.data();
    const int wanted = threads == 0 ? omp_get_num_procs() : std::clamp(threads, 1, kMaxThreads);
    // Only the threads that can be started (display never fails: it maps on fewer).
    const int team = wanted > 1 && img.rgb.size() >= kParallelDisplayFrom ? detail::probe_team(wanted).threads : 1;
    // Rows are independent. Flat-coloured images are runs of equal colours: each row maps a
    // colour once per run, starting its own run, so the bytes do not depend on the split.
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
    for (int r = 0; r < rows; ++r) {
        const Color* src = rgb + std::size_t(r) * std::size_t(width);
        std::uint8_t* dst = out + std::size_t(rows - 1 - r) * std::size_t(width) * 3;
        // A pixel is compared with the run's colour by its bits (a NaN run stays one run) and
        // written as 4 bytes, the 4th overwritten by the next pixel; the row's last pixel is
        // written as 3, so no write leaves the row (another thread's).
        Color last = src[0];
        std::uint32_t word = packed(map(last));
        for (int c = 0; c + 1 < width; ++c) {
            if (std::memcmp(&src[c], &last, sizeof last) != 0) last = src[c], word = packed(map(last));
            std::memcpy(dst + 3 * c, &word, 4);
        }
        if (std::memcmp(&src[width - 1], &last, sizeof last) != 0) word = packed(map(src[width - 1]));
        std::memcpy(dst + 3 * (width - 1), &word, 3);
    }
    return img;
}

}  // namespace lanecast
