#pragma once
/// \file builtin_scenes.hpp
/// The scenes compiled into the tool: the chapter's figures (examples/scenes/*.json) and
/// seeded procedural scenes for benchmarks.
#include <lanecast/scenefile/scene_file.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scenefile {

/// "chapter3-opener", "fig3-18-red-sphere", "fig3-20-two-spheres-plane",
/// "fig3-21-two-spheres-plane-300", "random-1000", "random-100000", in that order.
[[nodiscard]] std::vector<std::string> builtin_scene_names();

/// The built-in scene called `name`; an unknown name is an error that lists the names.
[[nodiscard]] Expected<SceneDescription> load_builtin(std::string_view name);

/// Standard input for "-"; a file if `name_or_path` ends in ".json" or names an existing
/// file; else a built-in scene (whose origin is "built-in scene NAME"). `limits` apply to files.
[[nodiscard]] Expected<SceneDescription> load_scene(const std::string& name_or_path, const SceneLimits& limits = {});

}  // namespace lanecast::scenefile
