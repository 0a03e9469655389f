#include "variants.hpp"

#include "timing.hpp"

#include <numerics/evaluate.hpp>

#include <algorithm>
#include <map>
#include <utility>

namespace report {

std::vector<Variant> all_variants() {
    std::vector<Variant> out;
    for (const bool ortho : {false, true})
        for (const bool is_float : {true, false})
            for (const auto q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook})
                out.push_back({std::string(is_float ? "float" : "double") +
                                   (q == lanecast::Quadratic::stable ? " stable" : " textbook") + (ortho ? " ortho" : ""),
                               is_float, q, ortho});
    return out;
}

namespace {

Row row_of(const Variant& v, const numerics::Family& f, numerics::Path path, double ns, const numerics::ErrorStats& s) {
    Row r;
    r.variant = v.name, r.family = f.name, r.mode = numerics::to_string(f.mode), r.path = numerics::to_string(path);
    r.ns_per_test = ns;
    r.rays = s.rays, r.compared = s.compared, r.misclassified = s.misclassified, r.ambiguous = s.ambiguous;
    r.hard = s.hard_total();
    r.p50 = s.quantile(0.5), r.p99 = s.quantile(0.99), r.max = s.max_error();
    r.cond_max = s.conditioned_quantile(1), r.max_ulps = s.max_ulps;
    return r;
}

// The families of one precision and mode with their references, drawn once for all variants.
template <class T>
lanecast::Expected<std::vector<numerics::ReferencedFamily<T>>> referenced(numerics::Mode mode) {
    std::vector<numerics::ReferencedFamily<T>> out;
    for (const numerics::FamilyInfo& info : numerics::families()) {
        if (std::find(info.modes.begin(), info.modes.end(), mode) == info.modes.end()) continue;
        auto rf = numerics::reference<T>(info, mode, numerics::default_seed(info.name, mode));
        if (!rf) return lanecast::Expected<std::vector<numerics::ReferencedFamily<T>>>::failure(rf.error());
        out.push_back(std::move(rf.value()));
    }
    return out;
}

// References of one precision per mode, drawn on first use and shared by its variants.
template <class T>
using FamilySets = std::map<numerics::Mode, std::vector<numerics::ReferencedFamily<T>>>;

template <class T>
lanecast::Status add_rows(const Variant& v, lanecast::Isa isa, double ns, FamilySets<T>& cache, std::vector<Row>& rows,
                          std::string& error) {
    const numerics::Mode mode = v.ortho ? numerics::Mode::ortho : numerics::Mode::general;
    if (cache.find(mode) == cache.end()) {
        auto made = referenced<T>(mode);
        if (!made) return error = made.error(), lanecast::Status::invalid_argument;
        cache.emplace(mode, std::move(made.value()));
    }
    const numerics::Path path = v.ortho ? numerics::Path::coherent : numerics::Path::packet;
    for (const auto& rf : cache.at(mode)) {
        const auto stats = numerics::evaluate<T>(rf, v.q, isa, path);
        if (!stats) return error = stats.error(), lanecast::Status::invalid_argument;
        rows.push_back(row_of(v, rf.family, path, ns, *stats));
    }
    return lanecast::Status::ok;
}

}  // namespace

lanecast::Expected<std::vector<Row>> measure_rows(lanecast::Isa isa, int repetitions) {
    std::vector<Row> rows;
    std::string error;
    FamilySets<float> f32;
    FamilySets<double> f64;
    for (const Variant& v : all_variants()) {
        const double ns = ns_per_test(v, isa, repetitions);
        const lanecast::Status st = v.is_float ? add_rows<float>(v, isa, ns, f32, rows, error)
                                               : add_rows<double>(v, isa, ns, f64, rows, error);
        if (st != lanecast::Status::ok) return lanecast::Expected<std::vector<Row>>::failure(error);
    }
    return rows;
}

}  // namespace report
