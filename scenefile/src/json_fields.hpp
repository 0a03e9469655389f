#pragma once
/// \file json_fields.hpp
/// Typed, strict access to the fields of a parsed JSON object, with errors that name the path.
#include <lanecast/vec3.hpp>

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>
#include <string_view>

namespace lanecast::scenefile::detail {

using Json = nlohmann::json;

/// `text` as a JSON string: quoted, control characters escaped, invalid UTF-8 replaced, so that a
/// message naming a key or value from the file stays on one line.
[[nodiscard]] std::string json_quoted(const std::string& text);

/// Thrown by the readers below and caught in parse_scene, which turns it into an Expected
/// error; it never leaves the library. `message` is e.g. "objects[3]: radius: expected a number".
struct FieldError {
    std::string message;
};

/// A JSON object found at `where` ("" for the top level, "view_plane", "objects[3]").
class ObjectReader {
public:
    /// Throws FieldError "WHERE: expected an object" if `value` is not an object.
    ObjectReader(const Json& value, std::string where);

    /// Throws "WHERE: unknown key \"k\"" for the first key not in `allowed`.
    void only_keys(std::initializer_list<std::string_view> allowed) const;
    [[nodiscard]] bool has(const char* key) const;
    /// The value of `key`; throws "WHERE: missing key \"key\"" when absent.
    [[nodiscard]] const Json& require(const char* key) const;

    /// A required number (or `fallback` when absent); throws "WHERE: key: expected a number".
    [[nodiscard]] double number(const char* key) const;
    [[nodiscard]] double number(const char* key, double fallback) const;
    /// An integer in 1..INT_MAX, or `fallback` when absent.
    [[nodiscard]] int positive_int(const char* key, int fallback) const;
    [[nodiscard]] std::string text(const char* key) const;
    [[nodiscard]] std::string text(const char* key, std::string fallback) const;
    /// An array of exactly 3 numbers.
    [[nodiscard]] Vec3 vec3(const char* key) const;
    /// An array of exactly 3 numbers, rounded to float.
    [[nodiscard]] Color color(const char* key) const;

    /// Throws "WHERE: key: what".
    [[noreturn]] void fail(const char* key, const std::string& what) const;

private:
    const Json& object_;
    std::string where_;
};

}  // namespace lanecast::scenefile::detail
