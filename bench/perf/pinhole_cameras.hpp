#pragma once
/// \file pinhole_cameras.hpp
/// The pinhole views the benchmarks render (docs/design.md §13): the opening image seen through
/// a pinhole ("chapter3-opener-pinhole") and a pinhole view of random-100000
/// ("random-100000-pinhole"), each with its scene's own view plane.
#include <lanecast/render.hpp>

namespace lanecast::bench {

/// The camera of the tool's built-in "chapter3-opener-pinhole" (scenefile/): the opener's
/// 35 spheres from above right, in its 400 × 400 frame of pixel size 0.5.
inline constexpr PinholeCamera kOpenerPinhole{{100, 80, 300}, {-10, -5, -100}, {0, 1, 0}, 370, 1};

/// The camera of the tool's built-in "random-100000-pinhole": the cube of spheres (x, y within
/// ±100, z from −200 to 50) from straight ahead.
inline constexpr PinholeCamera kRandomPinhole{{0, 0, 300}, {0, 0, -75}, {0, 1, 0}, 200, 1};

}  // namespace lanecast::bench
