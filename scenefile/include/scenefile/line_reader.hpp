#pragma once
/// \file scenefile/line_reader.hpp
/// Deprecated path, kept for one minor version (docs/design.md §15): include
/// <lanecast/scenefile/line_reader.hpp>, where the scene-file library's headers now live.
#include <lanecast/scenefile/line_reader.hpp>
