#include <scenefile/scene_file.hpp>
#include <scenefile/text_file.hpp>

#include "json_fields.hpp"

#include <cmath>
#include <filesystem>
#include <new>
#include <set>
#include <vector>

namespace lanecast::scenefile {
namespace {

using detail::FieldError;
using detail::Json;
using detail::ObjectReader;

/// Parses strictly: nlohmann keeps the last of duplicate keys silently, so the parser
/// callback tracks the keys of every open object and rejects a repeat.
Json parse_json(std::string_view text) {
    std::vector<std::set<std::string>> open_objects;
    auto callback = [&](int, Json::parse_event_t event, Json& parsed) {
        if (event == Json::parse_event_t::object_start) open_objects.emplace_back();
        if (event == Json::parse_event_t::object_end) open_objects.pop_back();
        if (event == Json::parse_event_t::key && !open_objects.back().insert(parsed.get<std::string>()).second)
            throw FieldError{"duplicate key " + detail::json_quoted(parsed.get<std::string>())};
        return true;
    };
    return Json::parse(text.begin(), text.end(), callback);
}

/// "[json.exception.parse_error.101] parse error at line 3, column 6: syntax error ..." →
/// "line 3, column 6: syntax error ...".
std::string tidy_json_message(std::string message) {
    const auto bracket = message.find("] ");
    if (message.starts_with("[json.exception.") && bracket != std::string::npos) message.erase(0, bracket + 2);
    if (message.starts_with("parse error at ")) message.erase(0, 15);
    return message;
}

Color non_negative_color(const ObjectReader& r, const char* key) {
    const Color c = r.color(key);
    for (float x : {c.r, c.g, c.b})
        if (!(std::isfinite(x) && x >= 0)) r.fail(key, "components must be finite and >= 0");
    return c;
}

double positive_number(const ObjectReader& r, const char* key, double fallback) {
    const double x = r.number(key, fallback);
    if (!(std::isfinite(x) && x > 0)) r.fail(key, "must be > 0");
    return x;
}

ViewPlane read_view_plane(const ObjectReader& r) {
    r.only_keys({"hres", "vres", "pixel_size", "gamma", "zw"});
    ViewPlane vp;
    vp.hres = r.positive_int("hres", vp.hres);
    vp.vres = r.positive_int("vres", vp.vres);
    vp.pixel_size = positive_number(r, "pixel_size", vp.pixel_size);
    vp.gamma = positive_number(r, "gamma", vp.gamma);
    vp.zw = r.number("zw", vp.zw);
    return vp;
}

/// "camera": {"type": "orthographic"} or {"type": "pinhole", eye, look_at, distance[, up, zoom]},
/// validated with the kernel's check_camera (docs/design.md §13).
Camera read_camera(const ObjectReader& r) {
    const std::string type = r.text("type");
    Camera c;
    if (type == "orthographic") {
        r.only_keys({"type"});
        return c;
    }
    if (type != "pinhole") r.fail("type", "expected \"orthographic\" or \"pinhole\", got " + detail::json_quoted(type));
    r.only_keys({"type", "eye", "look_at", "up", "distance", "zoom"});
    c.projection = Projection::pinhole;
    c.pinhole.eye = r.vec3("eye");
    c.pinhole.look_at = r.vec3("look_at");
    if (r.has("up")) c.pinhole.up = r.vec3("up");
    c.pinhole.distance = r.number("distance");
    c.pinhole.zoom = r.number("zoom", c.pinhole.zoom);
    if (const std::string err = check_camera(c); !err.empty()) throw FieldError{err};
    return c;
}

void add_object(const ObjectReader& r, SceneBuilder& builder) {
    const std::string type = r.text("type");
    if (type == "sphere") {
        r.only_keys({"type", "center", "radius", "color"});
        builder.add(SphereDesc{r.vec3("center"), r.number("radius"), r.color("color")});
    } else if (type == "plane") {
        r.only_keys({"type", "point", "normal", "color"});
        builder.add(PlaneDesc{r.vec3("point"), r.vec3("normal"), r.color("color")});
    } else {
        r.fail("type", "expected \"sphere\" or \"plane\", got " + detail::json_quoted(type));
    }
}

SceneDescription describe(const Json& root, const std::string& origin) {
    const ObjectReader top(root, "");
    top.only_keys({"name", "source", "view_plane", "camera", "background", "epsilon", "objects"});
    SceneDescription d;
    d.origin = origin;
    d.name = top.text("name", origin == "<stdin>" ? "stdin" : std::filesystem::path(origin).stem().string());
    d.source = top.text("source", "");
    if (top.has("view_plane")) d.view = read_view_plane(ObjectReader(top.require("view_plane"), "view_plane"));
    if (top.has("camera")) d.camera = read_camera(ObjectReader(top.require("camera"), "camera"));
    if (top.has("background")) d.builder.background(non_negative_color(top, "background"));
    const double epsilon = top.number("epsilon", 1e-6);
    if (!(std::isfinite(epsilon) && epsilon >= 0)) top.fail("epsilon", "must be >= 0");
    d.builder.epsilon(epsilon);
    const Json& objects = top.require("objects");
    if (!objects.is_array()) top.fail("objects", "expected an array");
    for (std::size_t i = 0; i < objects.size(); ++i)
        add_object(ObjectReader(objects[i], "objects[" + std::to_string(i) + "]"), d.builder);
    d.object_count = objects.size();
    return d;
}

}  // namespace

Expected<SceneDescription> parse_scene(std::string_view json_text, const std::string& origin) {
    using Result = Expected<SceneDescription>;
    try {
        return describe(parse_json(json_text), origin);
    } catch (const FieldError& e) {
        return Result::failure(origin + ": " + e.message);
    } catch (const Json::exception& e) {
        return Result::failure(origin + ": " + tidy_json_message(e.what()));
    } catch (const std::bad_alloc&) {
        return Result::failure(origin + ": out of memory");
    }
}

Expected<SceneDescription> load_scene_file(const std::string& path) {
    const auto text = read_text_file(path);
    if (!text) return Expected<SceneDescription>::failure(text.code(), text.error());
    return parse_scene(*text, input_name(path));
}

Expected<Scene> build_scene(const SceneDescription& desc, Precisions precisions, Quadratic quadratic,
                            Isa isa) {
    SceneBuilder builder = desc.builder;
    auto scene = builder.quadratic(quadratic).isa(isa).build(precisions);
    if (!scene) return Expected<Scene>::failure(scene.code(), desc.origin + ": " + scene.error());
    return scene;
}

}  // namespace lanecast::scenefile
