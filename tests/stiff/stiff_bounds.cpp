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

// Bounds = the measured value × 2 rounded up to two digits (errors) and × 2 rounded up (counts),
// 0 where nothing was measured. The measured maxima over every mode, path and ISA, over the
// default seeds and seeds 1..30 (LANECAST_TEST_SEED, tests/seed_sweep; AVX-512 machine, GCC 12
// Release; identical on every ISA) follow each row as "p99 max_well cond_max misclassified hard".
// The raw maximum is asserted only over rays with kappa ≤ 4 (ErrorStats::kWellConditioned).
// Over all rays it is the maximum of a heavy tail: the moving seeds raised it from 20–100 u on
// the default seeds to 1.5e3–3.2e4 u (regular, surface-origin, unnormalized, nonfinite), each
// time on a ray just outside a tangency band, where kappa (the condition factor of t, unbounded
// towards the band) was at least raw error / cond_max, 10^2–10^4 — so a bound on it would hold for the seeds it was
// measured on and not for the next. Those rays are still held to cond_max (error / kappa, all
// rays) and p99; where kappa ≤ 4 the stable raw error stays ≤ 5.4 u in every family. Grazing
// families have no ray with kappa ≤ 4 (d·n ≤ 1e-2), hence their 0. Stable: no
// misclassification, no hard failure, conditioned error ≤ 5 u everywhere. Textbook:
// far-small misclassifies up to 2870 of 12288 rays in float and returns 378 exit roots;
// overflow loses hits once b² = 4(f·d)² overflows (|f| > 9.2e18 in float).
constexpr Entry kTable[] = {
    {"regular", true, S, {12, 8, 5, 0, 0}},  // 5.63 3.99 2.5 0 0
    {"regular", true, X, {1.2e2, 6.1e2, 2.2e2, 2, 2}},  // 59.6 301 110 1 1
    {"regular", false, S, {21, 7.4, 5, 0, 0}},  // 10.4 3.7 2.48 0 0
    {"regular", false, X, {1.2e2, 5.5e2, 1.6e2, 0, 0}},  // 58.9 273 79.7 0 0
    {"far-small", true, S, {8.1, 11, 9.9, 0, 0}},  // 4.03 5.41 4.93 0 0
    {"far-small", true, X, {1.8e4, 2.1e4, 1.9e4, 5740, 756}},  // 8.95e+03 1.04e+04 9.2e+03 2870 378
    {"far-small", false, S, {7.3, 11, 10, 0, 0}},  // 3.6 5.17 4.99 0 0
    {"far-small", false, X, {3.6e7, 1.2e8, 5.9e7, 6, 4}},  // 1.77e+07 5.98e+07 2.92e+07 3 2
    {"huge-near", true, S, {1.9, 2.2, 1.3, 0, 0}},  // 0.93 1.08 0.643 0 0
    {"huge-near", true, X, {2.1, 2.7, 2, 0, 0}},  // 1.03 1.34 0.952 0 0
    {"huge-near", false, S, {2, 2.3, 1.4, 0, 0}},  // 0.957 1.1 0.659 0 0
    {"huge-near", false, X, {2, 2.8, 1.7, 0, 0}},  // 0.956 1.4 0.845 0 0
    {"tangent", true, S, {1.9e2, 6.8, 4.8, 0, 0}},  // 94.4 3.36 2.37 0 0
    {"tangent", true, X, {8.2e3, 2.3e2, 1.3e2, 50, 10}},  // 4.09e+03 111 62.4 25 5
    {"tangent", false, S, {2.3e4, 6.4, 4.5, 0, 0}},  // 1.13e+04 3.2 2.21 0 0
    {"tangent", false, X, {6.6e5, 2e2, 1.1e2, 6, 2}},  // 3.28e+05 99.3 51.2 3 1
    {"surface-origin", true, S, {19, 5.6, 3.7, 0, 0}},  // 9.47 2.8 1.85 0 0
    {"surface-origin", true, X, {19, 7.3, 5.5, 0, 0}},  // 9.47 3.64 2.71 0 0
    {"surface-origin", false, S, {33, 7.4, 4.5, 0, 0}},  // 16.5 3.65 2.22 0 0
    {"surface-origin", false, X, {29, 7.4, 7.3, 0, 0}},  // 14.3 3.67 3.62 0 0
    {"grazing-axis", true, S, {4, 0, 0.025, 0, 0}},  // 1.97 0 0.012 0 0
    {"grazing-axis", true, X, {4, 0, 0.025, 0, 0}},  // 1.97 0 0.012 0 0
    {"grazing-axis", false, S, {4.1, 0, 0.02, 0, 0}},  // 2.03 0 0.00971 0 0
    {"grazing-axis", false, X, {4.1, 0, 0.02, 0, 0}},  // 2.03 0 0.00971 0 0
    {"grazing-oblique", true, S, {7.5e5, 0, 1.6, 0, 0}},  // 3.7e+05 0 0.776 0 0
    {"grazing-oblique", true, X, {7.5e5, 0, 1.6, 0, 0}},  // 3.7e+05 0 0.776 0 0
    {"grazing-oblique", false, S, {6.7e5, 0, 1.7, 0, 0}},  // 3.32e+05 0 0.816 0 0
    {"grazing-oblique", false, X, {6.7e5, 0, 1.7, 0, 0}},  // 3.32e+05 0 0.816 0 0
    {"unnormalized", true, S, {11, 8.5, 4.7, 0, 0}},  // 5.38 4.21 2.35 0 0
    // Unnormalized and nonfinite rays are the regular family's rays (scaled directions; half
    // the lanes made non-finite), so textbook float may misclassify as many of them as it does
    // of the regular ones: the regular row's counts. Measured: nonfinite misclassified 1 (a
    // false hit at t = 36.2 against the exact 37.2, every path and ISA alike) on the commit seed
    // LANECAST_TEST_SEED=3366530240, after 0 over seeds 1..30.
    {"unnormalized", true, X, {92, 3.6e2, 2.1e2, 2, 2}},  // 45.7 176 100 0 0
    {"unnormalized", false, S, {16, 7.3, 5.4, 0, 0}},  // 7.71 3.62 2.69 0 0
    {"unnormalized", false, X, {79, 5.2e2, 1.5e2, 0, 0}},  // 39 255 74.7 0 0
    // p99 rests on the ~5 worst of ~470 valid rays in the coherent mode, so it moves with how many
    // ill-conditioned rays a seed draws: 11.9 over seeds 1..30, 35.8 on the commit seed
    // LANECAST_TEST_SEED=186858977 (cond_max 1.02 there: the errors are kappa's, not the solve's).
    {"nonfinite", true, S, {72, 7.6, 4.5, 0, 0}},  // 35.8 3.77 2.24 0 0
    {"nonfinite", true, X, {96, 3.4e2, 1.4e2, 2, 2}},  // 47.8 166 65.6 0 0 (1 misclassified on seed 3366530240)
    {"nonfinite", false, S, {1.2e2, 7.2, 4.9, 0, 0}},  // 55.7 3.57 2.44 0 0
    {"nonfinite", false, X, {1.3e2, 4.9e2, 1.5e2, 0, 0}},  // 62.7 244 74 0 0
    {"overflow", true, S, {11, 8.7, 8.4, 0, 0}},  // 5.44 4.32 4.15 0 0
    {"overflow", true, X, {7.8e3, 4e3, 2.2e3, 1200, 2}},  // 3.87e+03 1.99e+03 1.09e+03 600 1
    {"overflow", false, S, {8.3, 10, 8.4, 0, 0}},  // 4.1 4.96 4.15 0 0
    {"overflow", false, X, {2.1e8, 4.4e8, 3.1e8, 112, 20}},  // 1.05e+08 2.16e+08 1.55e+08 56 10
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
