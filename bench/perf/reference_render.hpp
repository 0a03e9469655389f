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

/// The reference's budget per render or check, in ray–object tests: it costs ~10 ns per test
/// (a virtual hit and a division per test), so ~1 s. Larger renders are reduced, larger checks
/// sampled (reference_stride).
inline constexpr double kMaxReferenceTests = 1e8;

/// The smallest pixel stride k ≥ 1 with (pixels / k) · objects ≤ kMaxReferenceTests: checking
/// every k-th pixel of `vp` (index row·hres + column) against the brute-force reference over
/// `objects` objects then stays within the budget.
[[nodiscard]] std::size_t reference_stride(const ViewPlane& vp, std::size_t objects);

/// The orthographic reference at pixels 0, stride, 2·stride, … (~10 ns per ray–object test,
/// spread over the OpenMP threads: every pixel of random-100000 at 400×400 takes ~1 min on
/// 2 cores, once per scene and view). Sets the world's view plane to `vp`.
[[nodiscard]] ReferenceFrame reference_frame(const BenchScene& s, const ViewPlane& vp, std::size_t stride = 1);

/// reference_frame(s, vp), computed once per `key` (the case's name) and cached.
[[nodiscard]] const ReferenceFrame& cached_reference(const std::string& key, const BenchScene& s, const ViewPlane& vp);

/// Empty if every pixel of `frame` passes check_hit and, where the ids agree, `image`
/// has the reference's bytes; else the first failure and the number of failing pixels.
[[nodiscard]] std::string check_frame(const BenchScene& s, const ViewPlane& vp, const ReferenceFrame& ref,
                                      const Frame& frame, const Image8& image, const Tolerance& tol);

}  // namespace lanecast::bench
