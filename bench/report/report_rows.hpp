#pragma once
// One row of the error-against-run-time report per variant and family, and its renderings.
#include <lanecast/scene.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace report {

/// A kernel variant the report times and judges: precision × formulation × path.
struct Variant {
    std::string name;       ///< e.g. "float stable", "float stable ortho"
    bool is_float = true;
    lanecast::Quadratic q = lanecast::Quadratic::stable;
    bool ortho = false;     ///< coherent packets with d = (0, 0, −1) (the orthographic fast path when stable)
};

/// The eight variants: {float, double} × {stable, textbook} on general packets, and the same
/// on coherent orthographic packets.
[[nodiscard]] std::vector<Variant> all_variants();

/// One variant on one family.
struct Row {
    std::string variant, family, mode, path;
    double ns_per_test = 0;  ///< median ns per ray–object test of the variant (same for all its rows)
    std::size_t rays = 0, compared = 0, misclassified = 0, ambiguous = 0, hard = 0;
    double p50 = 0, p99 = 0, max = 0, cond_max = 0, max_ulps = 0;
};

/// The Markdown table printed to stdout.
[[nodiscard]] std::string markdown(const std::vector<Row>& rows);
/// CSV with a header line, one line per row (bench/plots.py --errors draws it).
[[nodiscard]] std::string csv(const std::vector<Row>& rows);

}  // namespace report
