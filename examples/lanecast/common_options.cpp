#include "common_options.hpp"

#include "choices.hpp"

#include <lanecast/scenefile/builtin_scenes.hpp>

#include <lanecast/threads.hpp>
#include <lanecast/scenefile/text_file.hpp>

#include <cstdio>
#include <new>
#include <string_view>
#include <utility>

namespace lanecast::cli {

int fail(std::string message) {
    for (char& c : message)
        if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "lanecast: %s\n", message.c_str());
    return kExitError;
}

void add_threads_option(CLI::App& cmd, int& threads) {
    const CLI::Validator in_range(
        [](std::string& text) -> std::string {
            int value = 0;
            if (!CLI::detail::lexical_cast(text, value)) return "Value " + text + " is not an integer";
            // check_threads says "threads: must be ..."; CLI11 puts the option's own name first.
            const std::string why = check_threads(value);
            return why.empty() ? why : why.substr(std::string_view("threads: ").size());
        },
        "0.." + std::to_string(kMaxThreads));
    cmd.add_option("--threads", threads, "worker threads (0 = all cores)")->check(in_range)->capture_default_str();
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

Expected<LoadedScene> load_and_build(const SceneOptions& o) try {
    auto desc = scenefile::load_scene(o.scene, o.limits);
    if (!desc) return Expected<LoadedScene>::failure(desc.code(), desc.error());
    auto scene = scenefile::build_scene(*desc, precisions_for(to_precision(o.precision)),
                                        to_quadratic(o.quadratic), to_isa(o.isa));
    if (!scene) return Expected<LoadedScene>::failure(scene.code(), scene.error());
    return LoadedScene{std::move(desc).value(), std::move(scene).value()};
} catch (const std::bad_alloc&) {  // reading the file, or a message the loader could not build
    return Expected<LoadedScene>::failure(ErrorCode::out_of_memory, scenefile::input_name(o.scene) + ": out of memory reading the scene");
}

}  // namespace lanecast::cli
