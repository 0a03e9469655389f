#include "common_options.hpp"

#include "choices.hpp"

#include <scenefile/builtin_scenes.hpp>

#include <cstdio>
#include <utility>

namespace lanecast::cli {

int fail(std::string message) {
    for (char& c : message)
        if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "lanecast: %s\n", message.c_str());
    return kExitError;
}

void add_scene_options(CLI::App& cmd, SceneOptions& o, bool scene_required) {
    auto* scene = cmd.add_option("--scene", o.scene, "built-in scene name or scene file (.json)");
    if (scene_required) scene->required();
    else scene->capture_default_str();
    cmd.add_option("--precision", o.precision, "float or double")
        ->check(CLI::IsMember(precision_names()))->capture_default_str();
    cmd.add_option("--quadratic", o.quadratic, "sphere formulation: stable or textbook")
        ->check(CLI::IsMember(quadratic_names()))->capture_default_str();
    cmd.add_option("--isa", o.isa, "force an instruction set: best, sse4.2, avx2, avx512")
        ->check(CLI::IsMember(isa_names()))->capture_default_str();
    cmd.add_option("--max-scene-bytes", o.limits.max_bytes, "refuse a scene file larger than this (1GiB = 2^30, 1GB = 10^9)")
        ->transform(CLI::AsSizeValue(true))->capture_default_str();
    cmd.add_option("--max-scene-objects", o.limits.max_objects, "refuse a scene file with more objects than this")
        ->capture_default_str();
}

Expected<LoadedScene> load_and_build(const SceneOptions& o) {
    auto desc = scenefile::load_scene(o.scene, o.limits);
    if (!desc) return Expected<LoadedScene>::failure(desc.code(), desc.error());
    auto scene = scenefile::build_scene(*desc, precisions_for(to_precision(o.precision)),
                                        to_quadratic(o.quadratic), to_isa(o.isa));
    if (!scene) return Expected<LoadedScene>::failure(scene.code(), scene.error());
    return LoadedScene{std::move(desc).value(), std::move(scene).value()};
}

}  // namespace lanecast::cli
