// Far small spheres (docs/design.md §6, §8): the textbook discriminant b² − 4ac loses the hit/miss
// decision once (D/r)² nears 1/u; the stable perpendicular form keeps it. Prints the textbook
// failure rate per decade of D/r (the README's numbers) and asserts stable has none.
#include "stiff_cache.hpp"

#include <bound_report.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <cstdio>

namespace {

using numerics::Mode;
using numerics::Path;

// Misclassified + hard-failed rays of one formulation, per decade of D/r (1e2..1e7 → 0..4).
struct Decades {
    std::size_t bad[5] = {}, rays[5] = {};
};

template <class T>
Decades per_decade(const numerics::ReferencedFamily<T>& rf, lanecast::Quadratic q, Path path) {
    numerics::FamilyHits<T> hits;
    const auto stats = numerics::evaluate<T>(rf, q, lanecast::Isa::best, path, &hits);
    EXPECT_TRUE(stats.has_value()) << stats.error();
    Decades d;
    if (!stats) return d;
    for (std::size_t k = 0; k < rf.refs.size(); ++k) {
        // The generator stratifies D/r: case k of 48 lies in decade 5k/48 (far_small.cpp).
        const std::size_t decade = k * 5 / rf.refs.size();
        for (std::size_t i = 0; i < hits[k].size(); ++i) {
            const numerics::Verdict v = numerics::judge(rf.refs[k], i, hits[k][i]);
            d.rays[decade] += 1;
            d.bad[decade] += (v.misclassified || v.hard != 0) ? 1 : 0;
        }
    }
    return d;
}

// Textbook's failure rate must exceed min_textbook_rate if given (its known weakness is still
// there) and its failures per mode stay at most max_textbook_bad; stable never fails.
template <class T>
void compare(std::optional<double> min_textbook_rate, std::size_t max_textbook_bad) {
    const numerics::FamilyInfo& info = *numerics::find_family("far-small");
    for (const Mode mode : info.modes) {
        std::string error;
        const auto* rf = stiff::referenced<T>(info, mode, error);
        ASSERT_NE(rf, nullptr) << error;
        SCOPED_TRACE(std::string("mode ") + numerics::to_string(mode) + " seed " +
                     std::to_string(stiff::family_seed(info.name, mode)));
        const Path path = mode == Mode::general ? Path::packet : Path::coherent;
        const Decades text = per_decade(*rf, lanecast::Quadratic::textbook, path);
        const Decades stab = per_decade(*rf, lanecast::Quadratic::stable, path);
        std::size_t text_bad = 0, stab_bad = 0, total = 0;
        std::printf("[far-small] %s %-8s textbook misclassified+hard per decade of D/r:", stiff::precision_name<T>(),
                    numerics::to_string(mode));
        for (int k = 0; k < 5; ++k) {
            std::printf(" 1e%d:%.1f%%", k + 2, text.rays[k] ? 100.0 * double(text.bad[k]) / double(text.rays[k]) : 0.0);
            text_bad += text.bad[k], stab_bad += stab.bad[k], total += text.rays[k];
        }
        const double rate = double(text_bad) / double(total);
        std::printf("  all: %.1f%% textbook, %zu stable\n", 100 * rate, stab_bad);
        if (min_textbook_rate) {
            EXPECT_GT(rate, *min_textbook_rate) << "textbook no longer fails far small spheres: update DESIGN/README";
        }
        EXPECT_LE(text_bad, max_textbook_bad) << "textbook fails more far small spheres than measured";
        lanecast::bounds::report_bound(std::string("far-small textbook bad ") + stiff::precision_name<T>(),
                                       double(text_bad), double(max_textbook_bad));
        EXPECT_EQ(stab_bad, 0u) << "stable formulation misclassified far small spheres";
    }
}

// Float: measured 25.3% (general), 25.9% (coherent), 22.1% (ortho) of the rays, almost all
// of them at D/r ≥ 1e4 ((D/r)² ≥ 1e8 ≈ 1/u); stable: 0.
// At most 4× the maximum over seeds 1..30 (2870 rays in one mode).
TEST(FarSmall, FloatTextbookFailsStableDoesNot) { compare<float>(0.15, 11480); }

// Double: textbook fails only where (D/r)² approaches 1/u = 9e15, i.e. beyond this family's
// 1e7 (measured 0, 2 and 3 rays on the default seeds, at most 3 over seeds 1..30; asserted 4×
// that); its error is what shows it instead (next test). Stable: 0.
TEST(FarSmall, DoubleStableNeverFails) { compare<double>(std::nullopt, 12); }

// Double textbook p99 error measured 1.35e7 u (general) against stable's 3.3 u: the
// cancellation costs ~(D/r)²·u relative in the discriminant, which double survives only
// because 1e14 u is still < 1.
TEST(FarSmall, DoubleTextbookErrorIsMillionsOfUlps) {
    const numerics::FamilyInfo& info = *numerics::find_family("far-small");
    std::string error;
    const auto* rf = stiff::referenced<double>(info, Mode::general, error);
    ASSERT_NE(rf, nullptr) << error;
    const auto text = numerics::evaluate<double>(*rf, lanecast::Quadratic::textbook, lanecast::Isa::best, Path::packet);
    const auto stab = numerics::evaluate<double>(*rf, lanecast::Quadratic::stable, lanecast::Isa::best, Path::packet);
    ASSERT_TRUE(text.has_value() && stab.has_value());
    std::printf("[far-small] double p99 error: textbook %.3g u, stable %.3g u\n", text->quantile(0.99),
                stab->quantile(0.99));
    EXPECT_GT(text->quantile(0.99), 1e6);
    EXPECT_LT(stab->quantile(0.99), 10.0);
}

}  // namespace
