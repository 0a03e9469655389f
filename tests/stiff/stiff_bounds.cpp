#include "stiff_bounds.hpp"

#include <gtest/gtest.h>

#include <string>

namespace stiff {
namespace {

struct Entry {
    const char* family;
    bool is_float;
    lanecast::Quadratic q;
    Bound bound;
};

constexpr auto S = lanecast::Quadratic::stable;
constexpr auto X = lanecast::Quadratic::textbook;

// Bounds = the measured value × 2 rounded up to two digits (errors), × 1.25 rounded up
// (counts), 0 where nothing was measured. The measured maxima over every mode, path and ISA,
// over the default seeds and seeds 1..30 (LANECAST_TEST_SEED, tests/seed_sweep; AVX-512 machine,
// GCC 12 Release; identical on every ISA) follow each row as "p99 max cond_max misclassified
// hard". The moving seeds raised several maxima far above the default seeds' (regular,
// surface-origin, unnormalized max: ~30–50 u → 1.5e3–1.6e4 u, single rays next to the bands),
// so CI's commit-seed run leaves this suite out: a max over 31 seeds of a heavy tail is no
// bound on the next seed's. Stable: no misclassification, no hard failure, and
// a conditioned error ≤ 5 u everywhere; its large raw errors are the problem's own
// conditioning (tangent: 1/√Δ; grazing-oblique: the u/θ of d·n), not the formula's.
// Textbook: far-small misclassifies up to 2870 of 12288 rays in float and returns 378 exit
// roots; overflow loses hits once b² = 4(f·d)² overflows (|f| > 9.2e18 in float).
constexpr Entry kTable[] = {
    {"regular", true, S, {12, 4.1e3, 5, 0, 0}},  // 5.63 2.02e+03 2.5 0 0
    {"regular", true, X, {1.2e2, 4.1e3, 2.2e2, 2, 2}},  // 59.6 2.02e+03 110 1 1
    {"regular", false, S, {21, 3.1e3, 5, 0, 0}},  // 10.4 1.5e+03 2.48 0 0
    {"regular", false, X, {1.2e2, 4.4e3, 1.6e2, 0, 0}},  // 58.9 2.17e+03 79.7 0 0
    {"far-small", true, S, {8.1, 33, 9.9, 0, 0}},  // 4.03 16.3 4.93 0 0
    {"far-small", true, X, {1.8e4, 2.1e4, 1.9e4, 3588, 473}},  // 8.95e+03 1.04e+04 9.2e+03 2870 378
    {"far-small", false, S, {7.3, 1.1e2, 10, 0, 0}},  // 3.6 53.8 4.99 0 0
    {"far-small", false, X, {3.6e7, 4.3e8, 5.9e7, 4, 3}},  // 1.77e+07 2.14e+08 2.92e+07 3 2
    {"huge-near", true, S, {1.9, 2.2, 1.3, 0, 0}},  // 0.93 1.08 0.643 0 0
    {"huge-near", true, X, {2.1, 2.7, 2, 0, 0}},  // 1.03 1.34 0.952 0 0
    {"huge-near", false, S, {2, 2.3, 1.4, 0, 0}},  // 0.957 1.1 0.659 0 0
    {"huge-near", false, X, {2, 2.8, 1.7, 0, 0}},  // 0.956 1.4 0.845 0 0
    {"tangent", true, S, {1.9e2, 4.5e2, 4.8, 0, 0}},  // 94.4 222 2.37 0 0
    {"tangent", true, X, {8.2e3, 1.5e4, 1.3e2, 32, 7}},  // 4.09e+03 7.44e+03 62.4 25 5
    {"tangent", false, S, {2.3e4, 2.5e5, 4.5, 0, 0}},  // 1.13e+04 1.25e+05 2.21 0 0
    {"tangent", false, X, {6.6e5, 1.1e7, 1.1e2, 4, 2}},  // 3.28e+05 5.18e+06 51.2 3 1
    {"surface-origin", true, S, {19, 3.2e4, 3.7, 0, 0}},  // 9.47 1.59e+04 1.85 0 0
    {"surface-origin", true, X, {19, 3.2e4, 5.5, 0, 0}},  // 9.47 1.59e+04 2.71 0 0
    {"surface-origin", false, S, {33, 1.4e4, 4.5, 0, 0}},  // 16.5 6.53e+03 2.22 0 0
    {"surface-origin", false, X, {29, 1.4e4, 7.3, 0, 0}},  // 14.3 6.53e+03 3.62 0 0
    {"grazing-axis", true, S, {4, 4.6, 0.025, 0, 0}},  // 1.97 2.27 0.012 0 0
    {"grazing-axis", true, X, {4, 4.6, 0.025, 0, 0}},  // 1.97 2.27 0.012 0 0
    {"grazing-axis", false, S, {4.1, 4.6, 0.02, 0, 0}},  // 2.03 2.26 0.00971 0 0
    {"grazing-axis", false, X, {4.1, 4.6, 0.02, 0, 0}},  // 2.03 2.26 0.00971 0 0
    {"grazing-oblique", true, S, {7.5e5, 1.6e6, 1.6, 0, 0}},  // 3.7e+05 7.53e+05 0.776 0 0
    {"grazing-oblique", true, X, {7.5e5, 1.6e6, 1.6, 0, 0}},  // 3.7e+05 7.53e+05 0.776 0 0
    {"grazing-oblique", false, S, {6.7e5, 1.2e6, 1.7, 0, 0}},  // 3.32e+05 5.89e+05 0.816 0 0
    {"grazing-oblique", false, X, {6.7e5, 1.2e6, 1.7, 0, 0}},  // 3.32e+05 5.89e+05 0.816 0 0
    {"unnormalized", true, S, {11, 5.6e3, 4.7, 0, 0}},  // 5.38 2.78e+03 2.35 0 0
    {"unnormalized", true, X, {92, 5.6e3, 2.1e2, 0, 0}},  // 45.7 2.78e+03 100 0 0
    {"unnormalized", false, S, {16, 5.2e3, 5.4, 0, 0}},  // 7.71 2.57e+03 2.69 0 0
    {"unnormalized", false, X, {79, 5.2e3, 1.5e2, 0, 0}},  // 39 2.57e+03 74.7 0 0
    {"nonfinite", true, S, {24, 3.6e2, 4.5, 0, 0}},  // 11.9 177 2.24 0 0
    {"nonfinite", true, X, {96, 5.8e2, 1.4e2, 0, 0}},  // 47.8 286 65.6 0 0
    {"nonfinite", false, S, {1.2e2, 1.5e3, 4.9, 0, 0}},  // 55.7 707 2.44 0 0
    {"nonfinite", false, X, {1.3e2, 1.2e4, 1.5e2, 0, 0}},  // 62.7 5.92e+03 74 0 0
    {"overflow", true, S, {11, 11, 8.4, 0, 0}},  // 5.44 5.44 4.15 0 0
    {"overflow", true, X, {7.8e3, 7.8e3, 2.2e3, 750, 2}},  // 3.87e+03 3.87e+03 1.09e+03 600 1
    {"overflow", false, S, {8.3, 73, 8.4, 0, 0}},  // 4.1 36.2 4.15 0 0
    {"overflow", false, X, {2.1e8, 4.4e8, 3.1e8, 70, 13}},  // 1.05e+08 2.16e+08 1.55e+08 56 10
};

}  // namespace

const Bound& bound(std::string_view family, bool is_float, lanecast::Quadratic q) {
    for (const Entry& e : kTable)
        if (family == e.family && e.is_float == is_float && e.q == q) return e.bound;
    ADD_FAILURE() << "no bound for family " << family;
    static constexpr Bound kNothing{0, 0, 0, 0, 0};
    return kNothing;
}

}  // namespace stiff
