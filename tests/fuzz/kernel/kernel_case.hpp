#pragma once
/// \file kernel_case.hpp
/// One input of the kernel's differential fuzzer (docs/design.md §17): a small scene and some
/// rays, decoded from arbitrary bytes so that every byte string is a case.
#include <lanecast/scene.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

namespace lanecast_fuzz {

/// A scene description and the rays asked about it. Every ray is asked with the default
/// interval (epsilon, +inf) and with `intervals[i]`; packets use `masks[i / 8]`.
struct KernelCase {
    std::vector<std::variant<lanecast::SphereDesc, lanecast::PlaneDesc>> objects;  ///< in id order
    double epsilon = 1e-6;
    lanecast::Quadratic quadratic = lanecast::Quadratic::stable;
    std::vector<lanecast::Ray<double>> rays;            ///< 1..24 rays (at most 3 packets)
    std::vector<lanecast::Interval<double>> intervals;  ///< one per ray
    std::vector<lanecast::LaneMask> masks;              ///< one per packet of 8 rays
};

/// Decodes `bytes` (any length, missing bytes read as 0): objects with ordinary, extreme,
/// subnormal or non-finite values, duplicates, sometimes a seeded cloud of more spheres than
/// the BVH crossover; rays with any components, many aimed at an object; masks and intervals.
[[nodiscard]] KernelCase decode_case(std::span<const std::uint8_t> bytes);

/// A SceneBuilder holding the case's objects, epsilon and formulation.
[[nodiscard]] lanecast::SceneBuilder builder_of(const KernelCase& c);

}  // namespace lanecast_fuzz
