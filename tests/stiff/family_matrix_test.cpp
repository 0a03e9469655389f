// Every family × precision × formulation, on every path that computes t and every ISA:
// no hard failure, no misclassification outside the ambiguity bands (stable; textbook within
// its measured counts), error quantiles within the measured bounds (the raw maximum only over
// well-conditioned rays, see stiff_bounds.cpp), identical answers on
// every ISA, and the binned render identical to the unbinned one (docs/design.md §10).
#include "stiff_bounds.hpp"
#include "stiff_cache.hpp"

#include <bound_report.hpp>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

namespace {

using numerics::FamilyHits;
using numerics::FamilyInfo;
using numerics::Mode;
using numerics::Path;

struct MatrixCase {
    const FamilyInfo* family;
    bool is_float;
    lanecast::Quadratic q;
};

// gtest prints the parameter in test listings: name it instead of dumping its bytes.
void PrintTo(const MatrixCase& c, std::ostream* os) {
    *os << c.family->name << (c.is_float ? " float " : " double ") << stiff::to_string(c.q);
}

// "" if a and b hold bitwise the same answers, else where they first differ.
template <class T>
std::string first_difference(const FamilyHits<T>& a, const FamilyHits<T>& b) {
    for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
        for (std::size_t i = 0; i < a[k].size() && i < b[k].size(); ++i)
            if (a[k][i].id != b[k][i].id || std::memcmp(&a[k][i].t, &b[k][i].t, sizeof(T)) != 0)
                return "case " + std::to_string(k) + " ray " + std::to_string(i) + ": id " + std::to_string(a[k][i].id) +
                       " t " + std::to_string(double(a[k][i].t)) + " vs id " + std::to_string(b[k][i].id) + " t " +
                       std::to_string(double(b[k][i].t));
    return a.size() == b.size() ? "" : "different case counts";
}

void expect_within(const numerics::ErrorStats& s, const stiff::Bound& b, const std::string& name) {
    using lanecast::bounds::report_bound;
    report_bound("stiff " + name + " p99", s.quantile(0.99), b.p99);
    report_bound("stiff " + name + " max_well", s.max_well_conditioned(), b.max_well);
    report_bound("stiff " + name + " cond_max", s.conditioned_quantile(1), b.cond_max);
    report_bound("stiff " + name + " misclassified", double(s.misclassified), double(b.misclassified));
    report_bound("stiff " + name + " hard", double(s.hard_total()), double(b.hard));
    std::string examples;
    for (const std::string& e : s.examples) examples += "\n  " + e;
    EXPECT_LE(s.hard_total(), b.hard) << "rays with hard failures" << examples;
    EXPECT_LE(s.misclassified, b.misclassified) << "misclassified outside the bands" << examples;
    EXPECT_LE(s.quantile(0.99), b.p99) << "p99 scale-normalized error";
    EXPECT_LE(s.max_well_conditioned(), b.max_well) << "max scale-normalized error where kappa <= 4";
    EXPECT_LE(s.conditioned_quantile(1), b.cond_max) << "max conditioned error";
}

template <class T>
void check_family(const FamilyInfo& info, lanecast::Quadratic q) {
    const stiff::Bound& b = stiff::bound(info.name, sizeof(T) == sizeof(float), q);
    for (const Mode mode : info.modes) {
        std::string error;
        const auto* rf = stiff::referenced<T>(info, mode, error);
        ASSERT_NE(rf, nullptr) << error;
        SCOPED_TRACE(std::string("family ") + info.name + " mode " + numerics::to_string(mode) + " seed " +
                     std::to_string(stiff::family_seed(info.name, mode)));
        FamilyHits<T> binned;
        for (const Path path : numerics::kAllPaths) {
            if (!numerics::applicable(path, mode)) continue;
            FamilyHits<T> first;
            for (const lanecast::Isa isa : lanecast::supported_isas()) {
                SCOPED_TRACE(std::string("path ") + numerics::to_string(path) + " isa " + lanecast::to_string(isa));
                FamilyHits<T> hits;
                const auto stats = numerics::evaluate<T>(*rf, q, isa, path, &hits);
                ASSERT_TRUE(stats.has_value()) << stats.error();
                expect_within(*stats, b,
                              std::string(info.name) + " " + stiff::precision_name<T>() + " " + stiff::to_string(q));
                if (first.empty()) {
                    std::printf("[measured] %-15s %-8s %-6s %-8s %-15s %s\n", info.name, numerics::to_string(mode),
                                stiff::precision_name<T>(), stiff::to_string(q), numerics::to_string(path),
                                stats->summary().c_str());
                    first = std::move(hits);
                } else {
                    EXPECT_EQ(first_difference(first, hits), "") << "answers differ from " << lanecast::to_string(
                                                                        lanecast::supported_isas().front());
                }
            }
            if (path == Path::render_binned) binned = first;
            if (path == Path::render_unbinned) {
                EXPECT_EQ(first_difference(binned, first), "") << "binned vs unbinned render";
            }
        }
    }
}

class StiffMatrix : public testing::TestWithParam<MatrixCase> {};

TEST_P(StiffMatrix, BoundsHoldOnEveryPathAndIsa) {
    const MatrixCase& c = GetParam();
    if (c.is_float)
        check_family<float>(*c.family, c.q);
    else
        check_family<double>(*c.family, c.q);
}

std::vector<MatrixCase> all_cases() {
    std::vector<MatrixCase> out;
    for (const FamilyInfo& f : numerics::families())
        for (const bool is_float : {true, false})
            for (const auto q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook}) out.push_back({&f, is_float, q});
    return out;
}

std::string case_name(const testing::TestParamInfo<MatrixCase>& info) {
    std::string name = std::string(info.param.family->name) + (info.param.is_float ? "_float_" : "_double_") +
                       stiff::to_string(info.param.q);
    for (char& ch : name)
        if (ch == '-') ch = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Families, StiffMatrix, testing::ValuesIn(all_cases()), case_name);

}  // namespace
