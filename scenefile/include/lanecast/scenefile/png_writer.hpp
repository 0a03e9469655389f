#pragma once
/// \file png_writer.hpp
/// 8-bit RGB PNG output through libpng.
#include <lanecast/render.hpp>
#include <lanecast/scenefile/atomic_file.hpp>

#include <cstdio>
#include <string>

namespace lanecast::scenefile {

/// Writes `image` (rows top to bottom) as an 8-bit RGB PNG to `out`. Every libpng error is
/// caught; the error is "LABEL: <libpng's message>". Rejects an image whose size does not match
/// width × height × 3 or with width or height <= 0.
[[nodiscard]] Error write_png(std::FILE* out, const Image8& image, const std::string& label);

/// Writes `image` to `path` through an AtomicFile: an existing file is replaced only by a
/// complete PNG.
[[nodiscard]] Error save_png(const std::string& path, const Image8& image);

}  // namespace lanecast::scenefile
