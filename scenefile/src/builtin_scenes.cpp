#include <lanecast/scenefile/builtin_scenes.hpp>
#include <lanecast/scenefile/random_scene.hpp>

#include "embedded_scenes.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <utility>

namespace lanecast::scenefile {
namespace {

/// The procedural scenes: sphere count and seed (the seed is the count, for reproducibility).
struct RandomScene {
    const char* name;
    std::size_t count;
};
constexpr std::array<RandomScene, 2> kRandomScenes{{{"random-1000", 1000}, {"random-100000", 100000}}};

/// Built-in scenes seen through a pinhole camera (docs/design.md §13): another built-in's
/// objects and view plane, with this camera. The eyes frame every sphere of the scene.
struct PinholeScene {
    const char* name;
    const char* base;
    PinholeCamera camera;
};
const std::array<PinholeScene, 2> kPinholeScenes{{
    {"chapter3-opener-pinhole", "chapter3-opener", {{100, 80, 300}, {-10, -5, -100}, {0, 1, 0}, 370, 1}},
    {"random-100000-pinhole", "random-100000", {{0, 0, 300}, {0, 0, -75}, {0, 1, 0}, 200, 1}},
}};

std::string text(const Vec3& v) {
    char out[96];
    std::snprintf(out, sizeof out, "(%g, %g, %g)", v.x, v.y, v.z);
    return out;
}

bool is_file_name(const std::string& s) {
    std::error_code ec;
    return s == "-" || s.ends_with(".json") || std::filesystem::is_regular_file(s, ec);
}

/// Error messages about a built-in scene name it as such, not by a file the user does not have.
Expected<SceneDescription> as_builtin(Expected<SceneDescription> d) {
    if (d) d.value().origin = "built-in scene " + d->name;
    return d;
}

}  // namespace

std::vector<std::string> builtin_scene_names() {
    std::vector<std::string> names;
    for (const auto& e : detail::embedded_scenes()) {
        const auto d = parse_scene(e.json, e.file_name);
        names.push_back(d ? d->name : std::filesystem::path(e.file_name).stem().string());
    }
    for (const auto& r : kRandomScenes) names.emplace_back(r.name);
    for (const auto& p : kPinholeScenes) names.emplace_back(p.name);
    return names;
}

Expected<SceneDescription> load_builtin(std::string_view name) {
    for (const auto& p : kPinholeScenes) {
        if (name != p.name) continue;
        auto d = load_builtin(p.base);
        if (!d) return d;
        d.value().name = p.name;
        d.value().source += "; pinhole camera, eye " + text(p.camera.eye) + ", look_at " + text(p.camera.look_at) +
                            ", distance " + std::to_string(static_cast<int>(p.camera.distance));
        d.value().camera = Camera{Projection::pinhole, p.camera};
        return as_builtin(std::move(d));
    }
    for (const auto& e : detail::embedded_scenes()) {
        auto d = parse_scene(e.json, e.file_name);
        if (!d || d->name == name) return as_builtin(std::move(d));
    }
    for (const auto& r : kRandomScenes)
        if (name == r.name) return as_builtin(make_random_scene(r.count, r.count));
    std::string list;
    for (const auto& n : builtin_scene_names()) list += (list.empty() ? "" : ", ") + n;
    return Expected<SceneDescription>::failure("unknown scene \"" + std::string(name) +
                                               "\" (not a file; built-in scenes: " + list + ")");
}

Expected<SceneDescription> load_scene(const std::string& name_or_path, const SceneLimits& limits) {
    return is_file_name(name_or_path) ? load_scene_file(name_or_path, limits) : load_builtin(name_or_path);
}

}  // namespace lanecast::scenefile
