#pragma once
/// \file scenefile/output.hpp
/// Deprecated path, kept for one minor version (docs/design.md §15): include
/// <lanecast/scenefile/output.hpp>, where the scene-file library's headers now live.
#include <lanecast/scenefile/output.hpp>
