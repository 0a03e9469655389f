#include <lanecast/scenefile/scene_file.hpp>
#include <lanecast/scenefile/text_file.hpp>

#include "json_fields.hpp"
#include "scene_sax.hpp"
#include "sphere_array.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <new>
#include <optional>
#include <utility>

namespace lanecast::scenefile {
namespace {

using detail::FieldError;
using detail::Json;
using detail::ObjectReader;

/// A scene is text: bytes after a NUL would be invisible to anything reading it as a C string.
TextRules text_rules(const SceneLimits& limits) { return {.max_bytes = limits.max_bytes, .refuse_nul = true}; }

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

/// Where the objects go: the builder, the directory relative paths start from, the limit.
struct ObjectSink {
    SceneBuilder& builder;
    std::filesystem::path dir;
    std::uint64_t max_objects;
    std::size_t added = 0;
};

void add_object(const ObjectReader& r, ObjectSink& sink) {
    const std::string type = r.text("type");
    // Elements are limited while parsing; a sphere array can take the room of many.
    if (sink.added == sink.max_objects && type != "sphere_array") throw FieldError{detail::object_limit_error(sink.max_objects)};
    if (type == "sphere") {
        r.only_keys({"type", "center", "radius", "color"});
        sink.builder.add(SphereDesc{r.vec3("center"), r.number("radius"), r.color("color")});
        ++sink.added;
    } else if (type == "plane") {
        r.only_keys({"type", "point", "normal", "color"});
        sink.builder.add(PlaneDesc{r.vec3("point"), r.vec3("normal"), r.color("color")});
        ++sink.added;
    } else if (type == "sphere_array") {
        sink.added += detail::add_sphere_array(r, sink.dir, sink.added, sink.max_objects, sink.builder);
    } else {
        r.fail("type", "expected \"sphere\", \"plane\" or \"sphere_array\", got " + detail::json_quoted(type));
    }
}

/// Where a sphere array's relative paths start: the scene file's directory; the current
/// directory for standard input and for text whose origin has no directory.
std::filesystem::path scene_directory(const std::string& origin) {
    return origin == "<stdin>" ? std::filesystem::path() : std::filesystem::path(origin).parent_path();
}

/// The top-level keys of `root`; the objects went to `d.builder` while parsing.
void describe(const Json& root, SceneDescription& d) {
    const ObjectReader top(root, "");
    top.only_keys({"name", "source", "view_plane", "camera", "background", "epsilon", "objects"});
    d.name = top.text("name", d.origin == "<stdin>" ? "stdin" : std::filesystem::path(d.origin).stem().string());
    d.source = top.text("source", "");
    if (top.has("view_plane")) d.view = read_view_plane(ObjectReader(top.require("view_plane"), "view_plane"));
    if (top.has("camera")) d.camera = read_camera(ObjectReader(top.require("camera"), "camera"));
    if (top.has("background")) d.builder.background(non_negative_color(top, "background"));
    const double epsilon = top.number("epsilon", 1e-6);
    if (!(std::isfinite(epsilon) && epsilon >= 0)) top.fail("epsilon", "must be >= 0");
    d.builder.epsilon(epsilon);
    if (!top.require("objects").is_array()) top.fail("objects", "expected an array");
}

/// Each object is added to the builder as the parser completes it. The first bad object's error
/// waits until the parse and the top-level keys pass, so that errors come in the order a reader
/// checks them: the JSON text, the top level, then objects[0], objects[1], ...
SceneDescription read_scene(std::string_view text, const std::string& origin, const SceneLimits& limits) {
    SceneDescription d;
    d.origin = origin;
    ObjectSink sink{d.builder, scene_directory(origin), limits.max_objects};
    std::optional<FieldError> object_error;
    const auto add = [&](const Json& element, std::size_t i) {
        if (object_error) return;
        try {
            add_object(ObjectReader(element, "objects[" + std::to_string(i) + "]"), sink);
        } catch (FieldError& e) {
            object_error = std::move(e);
        }
    };
    const auto doc = detail::parse_streamed(text, limits.max_objects, add);
    describe(doc.root, d);
    if (object_error) throw std::move(*object_error);
    d.object_count = sink.added;
    return d;
}

}  // namespace

Expected<SceneDescription> parse_scene(std::string_view json_text, const std::string& origin,
                                       const SceneLimits& limits) {
    using Result = Expected<SceneDescription>;
    if (const std::string err = check_text(json_text, text_rules(limits)); !err.empty())
        return Result::failure(origin + ": " + err);
    try {
        return read_scene(json_text, origin, limits);
    } catch (const FieldError& e) {
        return Result::failure(origin + ": " + e.message);
    } catch (const std::bad_alloc&) {
        return Result::failure(origin + ": out of memory");
    }
}

Expected<SceneDescription> load_scene_file(const std::string& path, const SceneLimits& limits) {
    const auto text = read_text_file(path, text_rules(limits));
    if (!text) return Expected<SceneDescription>::failure(text.code(), text.error());
    return parse_scene(*text, input_name(path), limits);
}

Expected<Scene> build_scene(const SceneDescription& desc, Precisions precisions, Quadratic quadratic,
                            Isa isa) {
    SceneBuilder builder = desc.builder;
    auto scene = builder.quadratic(quadratic).isa(isa).build(precisions);
    if (!scene) return Expected<Scene>::failure(scene.code(), desc.origin + ": " + scene.error());
    return scene;
}

}  // namespace lanecast::scenefile
