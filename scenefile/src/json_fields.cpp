#include "json_fields.hpp"

#include "float_cast.hpp"

#include <climits>
#include <utility>

namespace lanecast::scenefile::detail {
namespace {

std::string prefix(const std::string& where) { return where.empty() ? std::string() : where + ": "; }

}  // namespace

std::string json_quoted(const std::string& text) { return Json(text).dump(-1, ' ', false, Json::error_handler_t::replace); }

ObjectReader::ObjectReader(const Json& value, std::string where)
    : object_(value), where_(std::move(where)) {
    if (!value.is_object())
        throw FieldError{where_.empty() ? "expected a JSON object at the top level"
                                        : where_ + ": expected an object"};
}

void ObjectReader::only_keys(std::initializer_list<std::string_view> allowed) const {
    for (const auto& item : object_.items()) {
        bool known = false;
        for (std::string_view k : allowed) known = known || k == item.key();
        if (!known) throw FieldError{prefix(where_) + "unknown key " + json_quoted(item.key())};
    }
}

bool ObjectReader::has(const char* key) const { return object_.contains(key); }

const Json& ObjectReader::require(const char* key) const {
    const auto it = object_.find(key);
    if (it == object_.end()) throw FieldError{prefix(where_) + "missing key \"" + key + "\""};
    return *it;
}

void ObjectReader::fail(const char* key, const std::string& what) const {
    throw FieldError{prefix(where_) + key + ": " + what};
}

double ObjectReader::number(const char* key) const {
    const Json& v = require(key);
    if (!v.is_number()) fail(key, "expected a number");
    return v.get<double>();
}

double ObjectReader::number(const char* key, double fallback) const {
    return has(key) ? number(key) : fallback;
}

int ObjectReader::positive_int(const char* key, int fallback) const {
    if (!has(key)) return fallback;
    const Json& v = require(key);
    bool ok = false;
    if (v.is_number_unsigned()) {
        const auto u = v.get<std::uint64_t>();
        ok = u >= 1 && u <= INT_MAX;
    } else if (v.is_number_integer()) {
        const auto i = v.get<std::int64_t>();
        ok = i >= 1 && i <= INT_MAX;
    }
    if (!ok) fail(key, "expected an integer in 1.." + std::to_string(INT_MAX));
    return v.get<int>();
}

std::string ObjectReader::text(const char* key) const {
    const Json& v = require(key);
    if (!v.is_string()) fail(key, "expected a string");
    return v.get<std::string>();
}

std::string ObjectReader::text(const char* key, std::string fallback) const {
    return has(key) ? text(key) : std::move(fallback);
}

Vec3 ObjectReader::vec3(const char* key) const {
    const Json& v = require(key);
    bool ok = v.is_array() && v.size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) ok = v[i].is_number();
    if (!ok) {
        const bool wrong_length = v.is_array() && v.size() != 3;
        fail(key, "expected an array of 3 numbers" +
                      (wrong_length ? ", got " + std::to_string(v.size()) + " elements" : std::string()));
    }
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

Color ObjectReader::color(const char* key) const {
    const Vec3 c = vec3(key);
    return {to_float(c.x), to_float(c.y), to_float(c.z)};
}

}  // namespace lanecast::scenefile::detail
