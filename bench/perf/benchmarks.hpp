#pragma once
/// \file benchmarks.hpp
/// The benchmark families of lanecast_bench; each registers every engine with the same
/// workload, so that every speed-up is a ratio within one run.
#include <array>
#include <cstddef>

namespace lanecast::bench {

/// Sphere counts of the sweeps (random scenes, seed = count).
inline constexpr std::array<std::size_t, 6> kSweepCounts{1, 10, 100, 1000, 10000, 100000};

/// render/<scene>/<engine>/<precision>/threads:<n>: the six built-in scenes and the opening
/// scene at 1920×1080; kernel (render_into + display: float, double; 1 and 2 threads; float
/// binning:off), kernel_image (render_image: float 1 and 2 threads, double), scalar_ref, embree.
void register_render_benchmarks();

/// render/<scene>/pinhole/<engine>/<precision>/threads:<n>: chapter3-opener and random-100000
/// through the cameras of pinhole_cameras.hpp; kernel, kernel_image, scalar_ref, embree.
void register_pinhole_benchmarks();

/// render/random-<n>/<view>/<engine>/float/<W>x<H>: the scale workload's n spheres through the
/// views of scale_views.hpp, kernel and embree (view_benchmarks.cpp; n = 10^7 only with
/// LANECAST_BENCH_HUGE=1).
void register_view_benchmarks();

/// intersect/<workload>/<rays>/<engine>/<precision>, rays = general | coherent, and
/// nan_lanes/spheres:256/<rays>/kernel/float/nan:<k>.
void register_intersect_benchmarks();

/// sweep/render/<n>/<engine>/<precision>: the random scenes' own 400×400 view.
void register_render_sweep();

/// sweep/intersect/<n>/<engine>/<precision>: general rays against random scenes.
void register_intersect_sweep();

/// scale/<n>/<pinhole|incoherent>/<packet|stream>/<kernel|kernel_bruteforce|embree>/<precision>,
/// occluded/<n>/<packet|stream>/<engine>/float and build/<n>/<kernel|embree> (scale_benchmarks.cpp).
void register_scale_benchmarks();

}  // namespace lanecast::bench
