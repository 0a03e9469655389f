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

// Bounds = the measured value × 2 rounded up (errors), × 1.25 rounded up (textbook counts),
// 0 where nothing was measured. The measured maxima over every mode, path and ISA (default
// seeds, AVX-512 machine, GCC 12 Release; identical on every ISA) follow each row as
// "p99 max cond_max misclassified hard". Stable: no misclassification, no hard failure, and
// a conditioned error ≤ 3.93 u everywhere; its large raw errors are the problem's own
// conditioning (tangent: 1/√Δ; grazing-oblique: the u/θ of d·n), not the formula's.
// Textbook: far-small misclassifies up to 2718 of 12288 rays in float and returns 277 exit
// roots; overflow loses hits once b² = 4(f·d)² overflows (|f| > 9.2e18 in float).
constexpr Entry kTable[] = {
    {"regular", true, S, {9.6, 67, 4, 0, 0}},  // 4.76 33.5 1.99 0 0
    {"regular", true, X, {69, 1.2e3, 1.4e2, 0, 0}},  // 34.5 551 65.2 0 0
    {"regular", false, S, {8.5, 79, 3.7, 0, 0}},  // 4.21 39.2 1.83 0 0
    {"regular", false, X, {75, 1.6e3, 1.2e2, 0, 0}},  // 37.4 755 58.4 0 0
    {"far-small", true, S, {6.7, 20, 7.9, 0, 0}},  // 3.35 9.62 3.93 0 0
    {"far-small", true, X, {1.6e4, 1.8e4, 1.7e4, 3398, 347}},  // 7.84e3 8.88e3 8.49e3 2718 277
    {"far-small", false, S, {6.6, 1.1e2, 7.3, 0, 0}},  // 3.27 53.8 3.64 0 0
    {"far-small", false, X, {2.8e7, 9.9e7, 3.4e7, 4, 0}},  // 1.36e7 4.94e7 1.67e7 3 0
    {"huge-near", true, S, {1.5, 2.1, 1.2, 0, 0}},  // 0.737 1.02 0.553 0 0
    {"huge-near", true, X, {1.6, 2.2, 1.4, 0, 0}},  // 0.791 1.1 0.665 0 0
    {"huge-near", false, S, {1.3, 2, 1.3, 0, 0}},  // 0.639 0.984 0.628 0 0
    {"huge-near", false, X, {1.6, 2.1, 1.5, 0, 0}},  // 0.784 1.02 0.75 0 0
    {"tangent", true, S, {1.3e2, 2.6e2, 3.7, 0, 0}},  // 62.9 128 1.81 0 0
    {"tangent", true, X, {2.4e3, 7.5e3, 38, 28, 5}},  // 1.19e3 3.71e3 19 22 4
    {"tangent", false, S, {8.3e3, 5.3e4, 3.4, 0, 0}},  // 4.15e3 2.61e4 1.68 0 0
    {"tangent", false, X, {4.5e5, 2.6e6, 63, 3, 0}},  // 2.21e5 1.26e6 31.5 2 0
    {"surface-origin", true, S, {6.8, 1.1e2, 2, 0, 0}},  // 3.38 53.7 0.983 0 0
    {"surface-origin", true, X, {6.6, 1.1e2, 2.6, 0, 0}},  // 3.3 53.7 1.28 0 0
    {"surface-origin", false, S, {7.9, 47, 2.3, 0, 0}},  // 3.94 23.4 1.12 0 0
    {"surface-origin", false, X, {7.2, 47, 2.3, 0, 0}},  // 3.57 23.4 1.12 0 0
    {"grazing-axis", true, S, {2.8, 2.9, 0.016, 0, 0}},  // 1.4 1.42 0.0077 0 0
    {"grazing-axis", true, X, {2.8, 2.9, 0.016, 0, 0}},  // 1.4 1.42 0.0077 0 0
    {"grazing-axis", false, S, {3.2, 3.4, 0.015, 0, 0}},  // 1.58 1.67 0.00726 0 0
    {"grazing-axis", false, X, {3.2, 3.4, 0.015, 0, 0}},  // 1.58 1.67 0.00726 0 0
    {"grazing-oblique", true, S, {4.4e5, 8.8e5, 1.4, 0, 0}},  // 2.2e5 4.38e5 0.675 0 0
    {"grazing-oblique", true, X, {4.4e5, 8.8e5, 1.4, 0, 0}},  // 2.2e5 4.38e5 0.675 0 0
    {"grazing-oblique", false, S, {6e5, 8.9e5, 1.5, 0, 0}},  // 2.97e5 4.44e5 0.702 0 0
    {"grazing-oblique", false, X, {6e5, 8.9e5, 1.5, 0, 0}},  // 2.97e5 4.44e5 0.702 0 0
    {"unnormalized", true, S, {7, 76, 2.8, 0, 0}},  // 3.49 38 1.4 0 0
    {"unnormalized", true, X, {66, 3.6e2, 57, 0, 0}},  // 32.8 179 28.4 0 0
    {"unnormalized", false, S, {6.7, 2e2, 3.2, 0, 0}},  // 3.35 97.8 1.58 0 0
    {"unnormalized", false, X, {72, 6.8e2, 80, 0, 0}},  // 35.8 338 39.9 0 0
    {"nonfinite", true, S, {24, 38, 3, 0, 0}},  // 11.9 18.9 1.47 0 0
    {"nonfinite", true, X, {67, 4.2e2, 56, 0, 0}},  // 33.4 206 27.8 0 0
    {"nonfinite", false, S, {9.8, 18, 3.5, 0, 0}},  // 4.86 8.75 1.73 0 0
    {"nonfinite", false, X, {66, 95, 60, 0, 0}},  // 32.9 47.1 29.8 0 0
    {"overflow", true, S, {5.1, 5.1, 4, 0, 0}},  // 2.55 2.55 2 0 0
    {"overflow", true, X, {8e2, 8e2, 5.5e2, 150, 0}},  // 400 400 275 120 0
    {"overflow", false, S, {6.5, 10, 5.7, 0, 0}},  // 3.21 4.96 2.82 0 0
    {"overflow", false, X, {7.6e7, 4.4e8, 3.1e8, 7, 4}},  // 3.8e7 2.16e8 1.55e8 5 3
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
