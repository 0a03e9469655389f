#pragma once
/// \file scenefile/builtin_scenes.hpp
/// Deprecated path, kept for one minor version (docs/design.md §15): include
/// <lanecast/scenefile/builtin_scenes.hpp>, where the scene-file library's headers now live.
#include <lanecast/scenefile/builtin_scenes.hpp>
