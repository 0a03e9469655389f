#pragma once
/// \file scenefile/text_file.hpp
/// Deprecated path, kept for one minor version (docs/design.md §15): include
/// <lanecast/scenefile/text_file.hpp>, where the scene-file library's headers now live.
#include <lanecast/scenefile/text_file.hpp>
