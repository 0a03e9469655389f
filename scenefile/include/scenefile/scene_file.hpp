#pragma once
/// \file scenefile/scene_file.hpp
/// Deprecated path, kept for one minor version (docs/design.md §15): include
/// <lanecast/scenefile/scene_file.hpp>, where the scene-file library's headers now live.
#include <lanecast/scenefile/scene_file.hpp>
