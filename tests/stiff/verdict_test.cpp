// The metrics themselves (numerics/verdict.hpp): fabricated kernel answers against the quad
// reference must raise exactly the flags they deserve, or the stiff suite could not fail.
#include <numerics/paths.hpp>
#include <numerics/verdict.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using Hit = lanecast::Hit<float>;
constexpr float kInf = std::numeric_limits<float>::infinity();

class VerdictTest : public testing::Test {
protected:
    void SetUp() override {
        numerics::add_sphere(case_, {0, 0, 0}, 1);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        case_.rays = {
            {0, 0, 5, 0, 0, -1},    // 0: entry 4, exit 6
            {nan, 0, 5, 0, 0, -1},  // 1: invalid
            {1, 0, 5, 0, 0, -1},    // 2: exactly tangent (inside the band)
            {3, 0, 5, 0, 0, -1},    // 3: a clear miss
            {0, 0, 1 + 1e-6, 0, 0, -1},  // 4: just off the surface: roots 0.95e-6 (< epsilon) and 2
        };
        auto scene = numerics::build_scene(case_, lanecast::Quadratic::stable, lanecast::Isa::best);
        ASSERT_TRUE(scene.has_value()) << scene.error();
        ref_.emplace(case_, *scene);
    }
    numerics::Verdict judge(std::size_t ray, Hit h) const { return numerics::judge(*ref_, ray, h); }

    numerics::Case case_;
    std::optional<numerics::QuadReference<float>> ref_;
};

TEST_F(VerdictTest, ExactAnswerIsComparedWithZeroError) {
    const auto v = judge(0, {4, 0});
    EXPECT_TRUE(v.compared);
    EXPECT_EQ(v.error, 0);
    EXPECT_EQ(v.ulps, 0);
    EXPECT_FALSE(v.misclassified || v.ambiguous || v.hard != 0);
}

TEST_F(VerdictTest, OneUlpOffIsOneUlp) {
    const auto v = judge(0, {std::nextafter(4.0f, 5.0f), 0});
    EXPECT_TRUE(v.compared);
    EXPECT_EQ(v.ulps, 1);
    EXPECT_GT(v.error, 0);
}

TEST_F(VerdictTest, ExitRootIsAHardFailure) {
    const auto v = judge(0, {6, 0});
    EXPECT_NE(v.hard & numerics::kExitRoot, 0u);
    EXPECT_TRUE(v.misclassified);
}

TEST_F(VerdictTest, NonFiniteOrEpsilonHitsAreHardFailures) {
    EXPECT_NE(judge(0, {std::numeric_limits<float>::quiet_NaN(), 0}).hard & numerics::kNonFiniteHit, 0u);
    EXPECT_NE(judge(0, {kInf, 0}).hard & numerics::kNonFiniteHit, 0u);
    EXPECT_NE(judge(0, {float(1e-6), 0}).hard & numerics::kBehindEpsilon, 0u);
    EXPECT_NE(judge(0, {-4, 0}).hard & numerics::kBehindEpsilon, 0u);
}

TEST_F(VerdictTest, MalformedResultsAreHardFailures) {
    EXPECT_NE(judge(0, {4, 1}).hard & numerics::kMalformed, 0u);   // no object 1
    EXPECT_NE(judge(0, {4, -1}).hard & numerics::kMalformed, 0u);  // a miss with finite t
}

TEST_F(VerdictTest, HitOnAnInvalidRayIsAHardFailure) {
    EXPECT_NE(judge(1, {4, 0}).hard & numerics::kInvalidRayHit, 0u);
    EXPECT_EQ(judge(1, {kInf, -1}).hard, 0u);
}

TEST_F(VerdictTest, ClearMissOrClearHitGotWrongIsMisclassified) {
    const auto missed = judge(0, {kInf, -1});
    EXPECT_TRUE(missed.misclassified);
    EXPECT_FALSE(missed.ambiguous);
    EXPECT_TRUE(judge(3, {5, 0}).misclassified);
}

TEST_F(VerdictTest, TangentRayIsAmbiguousEitherWay) {
    for (const Hit h : {Hit{kInf, -1}, Hit{5, 0}}) {
        const auto v = judge(2, h);
        EXPECT_FALSE(v.misclassified) << h.id;
        EXPECT_FALSE(v.compared) << "t is ill-conditioned in the band";
    }
}

TEST_F(VerdictTest, RootWithinEpsilonBandIsAmbiguous) {
    // The reference rejects the near root 9.5e-7 (epsilon = 1e-6) and takes 2; a kernel that
    // rounded the near root up to 1.1e-6 took it — within rounding of epsilon (the band is
    // 8u(|f| + r) = 9.5e-7 here), so that is no misclassification; 1e-5 would be one.
    const auto v = judge(4, {1.1e-6f, 0});
    EXPECT_TRUE(v.ambiguous);
    EXPECT_FALSE(v.misclassified);
    EXPECT_TRUE(judge(4, {1e-5f, 0}).misclassified);
    EXPECT_TRUE(judge(4, {2, 0}).compared);
}

}  // namespace
