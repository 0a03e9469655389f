#pragma once
/// \file scenefile/rays_csv.hpp
/// Deprecated path, kept for one minor version (docs/design.md §15): include
/// <lanecast/scenefile/rays_csv.hpp>, where the scene-file library's headers now live.
#include <lanecast/scenefile/rays_csv.hpp>
