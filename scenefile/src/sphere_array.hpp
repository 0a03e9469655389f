#pragma once
/// \file sphere_array.hpp
/// A scene object that stands for many spheres: {"type": "sphere_array", "npy": "p.npy"} with
/// an (N, 4) float array of cx, cy, cz, r, and optionally "colors_npy": an (N, 3) array of
/// r, g, b (default white). For particle data, where JSON would be 100 bytes and a parse per sphere.
#include "json_fields.hpp"

#include <lanecast/scene.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace lanecast::scenefile::detail {

/// Adds the array's spheres to `builder`, which holds `added` <= `max_objects` objects already;
/// relative paths are taken from `dir`. Returns how many were added; throws FieldError such as
/// "objects[2]: npy: data/p.npy: npy header: shape (5, 3): expected (N, 4)", or
/// "objects: more than the limit of N objects" before reading the data of too many.
std::size_t add_sphere_array(const ObjectReader& r, const std::filesystem::path& dir, std::size_t added,
                             std::uint64_t max_objects, SceneBuilder& builder);

}  // namespace lanecast::scenefile::detail
