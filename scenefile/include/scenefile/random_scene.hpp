#pragma once
/// \file scenefile/random_scene.hpp
/// Deprecated path, kept for one minor version (docs/design.md §15): include
/// <lanecast/scenefile/random_scene.hpp>, where the scene-file library's headers now live.
#include <lanecast/scenefile/random_scene.hpp>
