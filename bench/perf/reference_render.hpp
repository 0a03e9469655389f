#pragma once
/// \file reference_render.hpp
/// The scalar reference's render at every pixel, and the comparison of an engine's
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

/// The reference at every pixel (~10 ns per ray–object test, spread over the OpenMP threads:
/// ~1 min for random-100000 at 400×400 on 2 cores, once per scene and view).
/// Sets the world's view plane to `vp`.
[[nodiscard]] ReferenceFrame reference_frame(const BenchScene& s, const ViewPlane& vp);

/// reference_frame(s, vp), computed once per `key` (the case's name) and cached.
[[nodiscard]] const ReferenceFrame& cached_reference(const std::string& key, const BenchScene& s, const ViewPlane& vp);

/// Empty if every pixel of `frame` passes check_hit and, where the ids agree, `image`
/// has the reference's bytes; else the first failure and the number of failing pixels.
[[nodiscard]] std::string check_frame(const BenchScene& s, const ViewPlane& vp, const ReferenceFrame& ref,
                                      const Frame& frame, const Image8& image, const Tolerance& tol);

}  // namespace lanecast::bench
