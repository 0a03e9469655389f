#include "choices.hpp"

#include <utility>

namespace lanecast::cli {
namespace {

template <class E>
using Table = std::vector<std::pair<std::string, E>>;

template <class E>
std::vector<std::string> names_of(const Table<E>& table) {
    std::vector<std::string> names;
    for (const auto& [name, value] : table) names.push_back(name);
    return names;
}

template <class E>
E lookup(const Table<E>& table, const std::string& name) {
    for (const auto& [n, value] : table)
        if (n == name) return value;
    return table.front().second;
}

const Table<Precision> kPrecisions{{"float", Precision::f32}, {"double", Precision::f64}};
const Table<Quadratic> kQuadratics{{"stable", Quadratic::stable}, {"textbook", Quadratic::textbook}};
const Table<Tracer> kTracers{{"colour", Tracer::colour}, {"color", Tracer::colour},
                             {"depth", Tracer::depth},   {"normal", Tracer::normal},
                             {"id", Tracer::id}};
const Table<ToneMap> kTones{{"max-to-one", ToneMap::max_to_one}, {"clamp", ToneMap::clamp_to_colour}};
const Table<Isa> kIsas{{"best", Isa::best}, {"sse4.2", Isa::sse4_2}, {"avx2", Isa::avx2},
                       {"avx512", Isa::avx512}};

}  // namespace

const std::vector<std::string>& precision_names() { static const auto n = names_of(kPrecisions); return n; }
const std::vector<std::string>& quadratic_names() { static const auto n = names_of(kQuadratics); return n; }
const std::vector<std::string>& tracer_names() { static const auto n = names_of(kTracers); return n; }
const std::vector<std::string>& tone_names() { static const auto n = names_of(kTones); return n; }
const std::vector<std::string>& isa_names() { static const auto n = names_of(kIsas); return n; }

Precision to_precision(const std::string& name) { return lookup(kPrecisions, name); }
Quadratic to_quadratic(const std::string& name) { return lookup(kQuadratics, name); }
Tracer to_tracer(const std::string& name) { return lookup(kTracers, name); }
ToneMap to_tone(const std::string& name) { return lookup(kTones, name); }
Isa to_isa(const std::string& name) { return lookup(kIsas, name); }

Precisions precisions_for(Precision p) {
    return p == Precision::f32 ? Precisions::float_only : Precisions::double_only;
}

}  // namespace lanecast::cli
