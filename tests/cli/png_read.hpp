#pragma once
/// \file png_read.hpp
/// Reading PNG files back in tests (libpng's simplified API), independent of the writer.
#include <cstdint>
#include <string>
#include <vector>

namespace lanecast::testing {

/// A decoded image: RGB8, rows top to bottom. `ok` is false if the file is not a valid PNG.
struct DecodedPng {
    bool ok = false;
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;
    /// The pixel in column x of row y counted from the top.
    [[nodiscard]] std::vector<int> pixel(int x, int y) const;
};

[[nodiscard]] DecodedPng read_png(const std::string& path);

/// Width and height from the IHDR chunk, checking the 8-byte PNG signature; {-1, -1} if the
/// file does not start with a PNG signature and IHDR.
[[nodiscard]] std::pair<long, long> png_header_size(const std::string& bytes);

}  // namespace lanecast::testing
