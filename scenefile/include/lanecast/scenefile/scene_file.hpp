#pragma once
/// \file scene_file.hpp
/// The JSON scene format of docs/design.md §11, parsed into a view plane and a SceneBuilder.
#include <lanecast/render.hpp>
#include <lanecast/scene.hpp>
#include <lanecast/status.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace lanecast::scenefile {

/// A parsed scene file. The objects are not validated yet: `build_scene` does that.
struct SceneDescription {
    std::string name;              ///< the "name" field, else the file name without ".json"
    std::string source;            ///< the "source" field, else empty
    std::string origin;            ///< what error messages name: the path, "<stdin>", or "built-in scene NAME"
    ViewPlane view;                ///< "view_plane" (defaults 200×200, s = 1, gamma 1, zw 100)
    Camera camera;                 ///< "camera" (default orthographic)
    SceneBuilder builder;          ///< objects in file order (ids 0, 1, ...; one per sphere of an array), epsilon, background
    std::size_t object_count = 0;  ///< number of objects added to `builder`
};

/// How big a scene file may be (docs/design.md §17). The defaults take a JSON file of 10^7
/// spheres written compactly (about 100 bytes each); beyond them a file is refused with
/// "s.json: larger than the limit of 1073741824 bytes" or "s.json: objects: more than the limit
/// of 10000000 objects" before it is read whole or parsed. `lanecast --max-scene-bytes` and
/// `--max-scene-objects` raise them.
struct SceneLimits {
    std::uint64_t max_bytes = std::uint64_t{1} << 30;  ///< the file's size: 1 GiB
    std::uint64_t max_objects = 10'000'000;            ///< elements of "objects"
};

/// Parses a scene from JSON text. Format (every key but "objects" optional):
///   name, source: strings; epsilon: number >= 0 (default 1e-6); background: [r,g,b] >= 0;
///   view_plane: {hres, vres: integers > 0; pixel_size, gamma: numbers > 0; zw: number};
///   camera: {"type":"orthographic"} or {"type":"pinhole", eye:[x,y,z], look_at:[x,y,z],
///            distance: number, up:[x,y,z] (default [0,1,0]), zoom: number (default 1)},
///            refused as check_camera refuses it ("s.json: camera: eye equals look_at");
///   objects: array of {"type":"sphere", center:[x,y,z], radius, color:[r,g,b]} or
///            {"type":"plane", point:[x,y,z], normal:[x,y,z], color:[r,g,b]} — all four
///            keys of an object are required — or {"type":"sphere_array", npy: "p.npy"[,
///            colors_npy: "c.npy"]}: N spheres from an (N, 4) float .npy array (cx, cy, cz, r)
///            and an (N, 3) one (r, g, b; default white), paths relative to the directory of
///            `origin` (none for "<stdin>": the working directory).
/// Unknown keys, duplicate keys, wrong types and wrong array lengths are errors, and so is a
/// NUL byte anywhere ("s.json: NUL byte at offset 57", 0-based) or a text beyond `limits`. The
/// error is one line starting with "ORIGIN: ", e.g. "s.json: line 3, column 6: syntax error ...",
/// "s.json: objects[3]: radius: expected a number", "s.json: view_plane: unknown key \"hress\"";
/// the first one in this order: the JSON text, the top-level keys, objects in file order.
/// Time and memory are linear in the text's size: each object is added to `builder` when
/// parsed, and only then is the next one read. Never throws.
[[nodiscard]] Expected<SceneDescription> parse_scene(std::string_view json_text, const std::string& origin,
                                                     const SceneLimits& limits = {});

/// Reads the file at `path` ("-" = standard input, origin "<stdin>", default name "stdin")
/// and parses it with origin = path. A file beyond `limits.max_bytes` is refused before it is
/// read whole, and a NUL byte as soon as the block holding it is read. Never throws.
[[nodiscard]] Expected<SceneDescription> load_scene_file(const std::string& path, const SceneLimits& limits = {});

/// Builds `desc.builder` with the given settings. Validation errors of SceneBuilder::build are
/// returned as "ORIGIN: object 2 (plane): normal: must be non-zero and finite".
[[nodiscard]] Expected<Scene> build_scene(const SceneDescription& desc,
                                          Precisions precisions = Precisions::both,
                                          Quadratic quadratic = Quadratic::stable,
                                          Isa isa = Isa::best);

}  // namespace lanecast::scenefile
