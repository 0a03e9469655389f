#pragma once
/// \file view_check.hpp
/// An engine's frame of any view against the double scalar reference, sampled so that a check
/// costs at most kMaxReferenceTests ray–object tests (reference_render.hpp), whatever the scene
/// size: the tolerance and ambiguity bands are check_hit's (reference_check.hpp).
#include "bench_scenes.hpp"
#include "reference_check.hpp"

#include <scalar_ref/pinhole.hpp>

#include <string>

namespace lanecast::bench {

/// The reference's Pinhole with the same eye, look-at point, up vector, distance and zoom.
[[nodiscard]] scalar_ref::Pinhole<double> reference_camera(const PinholeCamera& c);

/// Every reference_stride-th pixel of `f` against the reference's answer for the ray the engine
/// cast there: pinhole_ray<float> for float engines (tol.is_float), pinhole_ray<double> else,
/// widened exactly; that ray must also be within rounding of the reference camera's own.
/// Not the reference camera's ray itself: its direction differs from the engine's by rounding,
/// which near grazing incidence moves t by more than the bounds for one ray allow (134 > 128 u
/// at pinhole-inside, whose eye is close to the origin, so the bound's |o| + |c| + r is small).
/// Empty if all pass, else the first failure and the count.
[[nodiscard]] std::string check_pinhole(const BenchScene& s, const ViewPlane& vp, const PinholeCamera& c,
                                        const Frame& f, const Tolerance& tol);

/// `f`, rendered through `vp` and `camera`, against the reference: check_pinhole for a pinhole;
/// for the orthographic view check_frame on every reference_stride-th pixel (hits and the
/// displayed colours). Sets the reference world's view plane to `vp`.
[[nodiscard]] std::string check_view(const BenchScene& s, const ViewPlane& vp, const Camera& camera, const Frame& f,
                                     const Tolerance& tol);

}  // namespace lanecast::bench
