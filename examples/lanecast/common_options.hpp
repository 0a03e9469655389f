#pragma once
/// \file common_options.hpp
/// What `render` and `cast` share: the scene options, loading and building, error exit.
#include <lanecast/scene.hpp>
#include <lanecast/scenefile/scene_file.hpp>

#include <CLI/CLI.hpp>

#include <string>

namespace lanecast::cli {

/// Exit status for any error (bad input, unwritable output, failed query).
inline constexpr int kExitError = 2;

/// Prints "lanecast: MESSAGE" (newlines flattened to spaces) on stderr; returns kExitError.
int fail(std::string message);

/// --threads for `render` and `cast`: 0 (all cores) to lanecast::kMaxThreads, checked by
/// lanecast::check_threads as the library and the Python module check theirs.
void add_threads_option(CLI::App& cmd, int& threads);

/// --scene, --precision, --quadratic, --isa, --max-scene-bytes, --max-scene-objects.
struct SceneOptions {
    std::string scene = "chapter3-opener";
    std::string precision = "float";
    std::string quadratic = "stable";
    std::string isa = "best";
    scenefile::SceneLimits limits;
};

/// Adds the SceneOptions flags to `cmd`; `--scene` is mandatory when `scene_required`.
void add_scene_options(CLI::App& cmd, SceneOptions& options, bool scene_required);

/// A scene description and the scene built from it for the options' precision.
struct LoadedScene {
    scenefile::SceneDescription description;
    Scene scene;
};

/// Loads (a file or a built-in) and builds; errors name the file and object, running out of
/// memory included ("s.json: out of memory reading the scene").
[[nodiscard]] Expected<LoadedScene> load_and_build(const SceneOptions& options);

}  // namespace lanecast::cli
