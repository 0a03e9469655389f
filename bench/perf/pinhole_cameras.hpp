#pragma once
/// \file pinhole_cameras.hpp
/// The pinhole views the benchmarks render (docs/design.md §13): the opening image seen through
/// a pinhole ("chapter3-opener-pinhole") and a pinhole view of random-100000
/// ("random-100000-pinhole"), each with its scene's own view plane.
#include <lanecast/render.hpp>

namespace lanecast::bench {

/// The opener's 35 spheres (within ±80 of the axis, z from 0 to −140) from above right, filling
/// the 400 × 400 frame of pixel size 0.5 (half-width 100 at d = 320: a 35° field).
inline constexpr PinholeCamera kOpenerPinhole{{60, 40, 300}, {0, 0, -40}, {0, 1, 0}, 320, 1};

/// random-100000's cube of spheres (x, y within ±100, z from −200 to 50) from straight ahead:
/// its front face z = 50 at distance 250 fills the frame (half-width 100 at d = 250).
inline constexpr PinholeCamera kRandomPinhole{{0, 0, 300}, {0, 0, 0}, {0, 1, 0}, 250, 1};

}  // namespace lanecast::bench
