#pragma once
/// \file scenefile/png_writer.hpp
/// Deprecated path, kept for one minor version (docs/design.md §15): include
/// <lanecast/scenefile/png_writer.hpp>, where the scene-file library's headers now live.
#include <lanecast/scenefile/png_writer.hpp>
