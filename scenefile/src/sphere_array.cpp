#include "sphere_array.hpp"

#include "float_cast.hpp"
#include "npy_rows.hpp"
#include "scene_sax.hpp"

#include <optional>
#include <string>

namespace lanecast::scenefile::detail {
namespace {

/// The rows of the file `key` names, read from `dir` when the path is relative.
NpyRows open_rows(const ObjectReader& r, const char* key, const std::filesystem::path& dir, std::size_t columns) {
    auto rows = NpyRows::open((dir / r.text(key)).string(), columns);
    if (!rows) r.fail(key, rows.error());
    return std::move(rows).value();
}

void check(const ObjectReader& r, const char* key, const std::optional<std::string>& error) {
    if (error) r.fail(key, *error);
}

}  // namespace

std::size_t add_sphere_array(const ObjectReader& r, const std::filesystem::path& dir, std::size_t added,
                             std::uint64_t max_objects, SceneBuilder& builder) {
    r.only_keys({"type", "npy", "colors_npy"});
    NpyRows spheres = open_rows(r, "npy", dir, 4);
    if (spheres.rows() > max_objects - added) throw FieldError{object_limit_error(max_objects)};
    std::optional<NpyRows> colors;
    if (r.has("colors_npy")) {
        colors.emplace(open_rows(r, "colors_npy", dir, 3));
        if (colors->rows() != spheres.rows())
            r.fail("colors_npy", std::to_string(colors->rows()) + " rows for " + std::to_string(spheres.rows()) +
                                     " spheres (one row per sphere)");
    }
    builder.reserve(added + spheres.rows());
    double s[4];
    double c[3] = {1, 1, 1};
    for (std::size_t i = 0; i < spheres.rows(); ++i) {
        check(r, "npy", spheres.next(s));
        if (colors) check(r, "colors_npy", colors->next(c));
        builder.add(SphereDesc{{s[0], s[1], s[2]}, s[3], {to_float(c[0]), to_float(c[1]), to_float(c[2])}});
    }
    check(r, "npy", spheres.finish());
    if (colors) check(r, "colors_npy", colors->finish());
    return spheres.rows();
}

}  // namespace lanecast::scenefile::detail
