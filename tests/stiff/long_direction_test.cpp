// Long directions against large spheres (found by this suite, fixed in kernel ac9cbfc): the
// stable solve must not overflow where neither the inputs nor t do.
#include "case_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// √(a·Δ) with a = d·d overflows float once |d|·√Δ > ~1.8e19 although a and Δ are ordinary
// floats; the lane then missed (q = +inf: c/q = 0 and q/a = +inf are both rejected). Here
// |d| = 1e10, r = 1e10 (a = Δ = 1e20, f·f = 9e20) and the exact entry root is t = 2; √a·√Δ
// cannot overflow before t does. Textbook overflows in b² here too — Listing 3.6's own limit,
// so only the stable formulation is asserted.
TEST(LongDirection, StableSolveSurvivesLongDirectionTimesLargeRadius) {
    numerics::Object sphere;
    sphere.sphere.radius = 1e10;
    const stiff::SingleRay c{{sphere}, {0, 0, 3e10, 0, 0, -1e10}, {}, 0};
    const auto answers = stiff::answers_everywhere<float>(c, lanecast::Quadratic::stable);
    ASSERT_FALSE(answers.empty());
    for (const auto& a : answers) {
        EXPECT_EQ(a.hit.id, 0) << a.where;
        EXPECT_NEAR(a.hit.t, 2.0f, 4 * std::numeric_limits<float>::epsilon()) << a.where;
    }
}

// Found by this suite: a direction whose d·d is not a normal float (|d| < ~1.1e-19 or
// > ~1.8e19) used to miss like a NaN lane, though t is an ordinary float here (2e20; 1e-19
// with epsilon 0). The kernel now rescales such lanes by a power of two (exact; t and epsilon
// scale exactly), see rescale_lanes in kernel/src/query/traverse.hpp.
TEST(LongDirection, TinyAndHugeDirectionsAreAnswered) {
    numerics::Object sphere;
    sphere.sphere.radius = 1;
    struct Probe {
        double dz, epsilon, t;
    };
    for (const Probe p : {Probe{-1e-20, 1e-6, 2e20}, Probe{-2e19, 0, 1e-19}}) {
        stiff::SingleRay c{{sphere}, {0, 0, 3, 0, 0, p.dz}, {}, 0};
        c.epsilon = p.epsilon;
        for (const auto q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook})
            for (const auto& a : stiff::answers_everywhere<float>(c, q)) {
                EXPECT_EQ(a.hit.id, 0) << a.where << " |d| = " << -p.dz;
                EXPECT_NEAR(a.hit.t, float(p.t), 4e-7 * p.t) << a.where;
            }
    }
}

}  // namespace
