// Huge sphere near the camera (docs/design.md §6): R = 1e6, camera 1 above the surface. f = o − c
// is ~R long and already rounded, so every formula's near root has a relative error of
// ~u·R/h in float — the documented limit, which double meets at double precision.
#include "stiff_cache.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

namespace {

using numerics::Mode;
using numerics::Path;

// Measured max relative error / (u·R/h), u = 2^-24 or 2^-53, over all modes and paths:
// float stable 1.19, float textbook 1.61, double stable 1.32, double textbook 1.60.
constexpr double kLimitFactor = 4;

template <class T>
double worst_relative(lanecast::Quadratic q) {
    const numerics::FamilyInfo& info = *numerics::find_family("huge-near");
    double worst = 0;
    for (const Mode mode : info.modes) {
        std::string error;
        const auto* rf = stiff::referenced<T>(info, mode, error);
        EXPECT_NE(rf, nullptr) << error;
        if (rf == nullptr) return worst;
        for (const Path path : numerics::kAllPaths) {
            if (!numerics::applicable(path, mode)) continue;
            SCOPED_TRACE(std::string("mode ") + numerics::to_string(mode) + " path " + numerics::to_string(path) +
                         " seed " + std::to_string(stiff::family_seed(info.name, mode)));
            const auto s = numerics::evaluate<T>(*rf, q, lanecast::Isa::best, path);
            EXPECT_TRUE(s.has_value()) << (s ? "" : s.error());
            if (!s) continue;
            EXPECT_EQ(s->misclassified, 0u);
            EXPECT_EQ(s->hard_total(), 0u);
            EXPECT_EQ(s->compared, s->rays) << "every ray hits the huge sphere";
            worst = std::max(worst, s->max_rel);
        }
    }
    return worst;
}

template <class T>
void check(lanecast::Quadratic q) {
    const double u = std::numeric_limits<T>::epsilon() / 2;
    const double limit = u * numerics::kHugeRadius / numerics::kHugeHeight;
    const double worst = worst_relative<T>(q);
    std::printf("[huge-near] %s %-8s max relative error %.3g = %.2f u*R/h (u*R/h = %.3g)\n", stiff::precision_name<T>(),
                stiff::to_string(q), worst, worst / limit, limit);
    EXPECT_LE(worst, kLimitFactor * limit);
    // The limit is real: float cannot beat it with inputs rounded to float (if this fails,
    // the kernel found a way, and docs/design.md §6 should say so).
    EXPECT_GE(worst, 0.1 * limit);
}

TEST(HugeNear, FloatStableStaysWithinUTimesROverH) { check<float>(lanecast::Quadratic::stable); }
TEST(HugeNear, FloatTextbookStaysWithinUTimesROverH) { check<float>(lanecast::Quadratic::textbook); }
TEST(HugeNear, DoubleStableMeetsTheLimitInDouble) { check<double>(lanecast::Quadratic::stable); }
TEST(HugeNear, DoubleTextbookMeetsTheLimitInDouble) { check<double>(lanecast::Quadratic::textbook); }

}  // namespace
