#pragma once
/// \file scenefile/npy.hpp
/// Deprecated path, kept for one minor version (docs/design.md §15): include
/// <lanecast/scenefile/npy.hpp>, where the scene-file library's headers now live.
#include <lanecast/scenefile/npy.hpp>
