#include "names.hpp"

#include <pybind11/pybind11.h>

#include <initializer_list>
#include <utility>

namespace lanecast::python {
namespace {

template <class E>
using Table = std::initializer_list<std::pair<const char*, E>>;

/// The value called `name`, else ValueError("ARG: expected one of 'a', 'b', got 'x'").
template <class E>
E lookup(Table<E> table, const char* argument, const std::string& name) {
    std::string accepted;
    for (const auto& [n, value] : table) {
        if (name == n) return value;
        accepted += (accepted.empty() ? "'" : ", '") + std::string(n) + "'";
    }
    throw pybind11::value_error(std::string(argument) + ": expected one of " + accepted + ", got '" + name + "'");
}

}  // namespace

Quadratic to_quadratic(const std::string& name) {
    return lookup<Quadratic>({{"stable", Quadratic::stable}, {"textbook", Quadratic::textbook}}, "quadratic", name);
}

Precisions to_precisions(const std::string& name) {
    return lookup<Precisions>({{"both", Precisions::both},
                               {"float", Precisions::float_only},
                               {"double", Precisions::double_only}},
                              "precisions", name);
}

Precision to_precision(const std::string& name) {
    return lookup<Precision>({{"float", Precision::f32}, {"double", Precision::f64}}, "precision", name);
}

Tracer to_tracer(const std::string& name) {
    return lookup<Tracer>({{"colour", Tracer::colour}, {"color", Tracer::colour}, {"depth", Tracer::depth},
                           {"normal", Tracer::normal}, {"id", Tracer::id}},
                          "tracer", name);
}

ToneMap to_tone(const std::string& name) {
    return lookup<ToneMap>({{"max-to-one", ToneMap::max_to_one}, {"clamp", ToneMap::clamp_to_colour}}, "tone", name);
}

}  // namespace lanecast::python
