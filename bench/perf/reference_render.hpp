#pragma once
/// \file reference_render.hpp
/// The scalar reference's render at a sample of pixels, and the comparison of an engine's
/// frame and 8-bit image with it.
#include "bench_scenes.hpp"
#include "reference_check.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lanecast::bench {

/// Reference answers at pixels[k] (index row·hres + column, row 0 = bottom).
struct ReferenceFrame {
    std::vector<std::size_t> pixels;
    std::vector<RefHit> hits;
    std::vector<std::array<std::uint8_t, 3>> rgb;  ///< World::display_pixel's bytes
};

/// Every pixel when pixels × objects ≤ max_tests, else every k-th pixel (k as small as keeps
/// the reference within max_tests ray–object tests: about a second).
/// Sets the world's view plane to `vp`.
[[nodiscard]] ReferenceFrame reference_frame(const BenchScene& s, const ViewPlane& vp, double max_tests = 1e8);

/// reference_frame(s, vp), computed once per `key` (the case's name) and cached.
[[nodiscard]] const ReferenceFrame& cached_reference(const std::string& key, const BenchScene& s, const ViewPlane& vp);

/// Empty if every sampled pixel of `frame` passes check_hit and, where the ids agree, `image`
/// has the reference's bytes; else the first failure and the number of failing pixels.
[[nodiscard]] std::string check_frame(const BenchScene& s, const ViewPlane& vp, const ReferenceFrame& ref,
                                      const Frame& frame, const Image8& image, const Tolerance& tol);

}  // namespace lanecast::bench
