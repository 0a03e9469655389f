// Overflow of |f|² = |o − c|² in float (|f| > ~1.8e19, docs/design.md §6): the answer must be a
// miss or the entry root, never the exit root — on every path, ISA and formulation.
#include "case_runner.hpp"
#include "stiff_cache.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

numerics::Object big_sphere() {
    numerics::Object o;
    o.sphere.radius = 1e18;  // entry at |f| − r, exit at |f| + r: far apart even in float
    return o;
}

// "entry", "miss", or what else the answer is, for a ray at distance `dist` from the centre.
template <class T>
std::string classify(const lanecast::Hit<T>& h, double dist) {
    if (h.id == -1 && h.t == std::numeric_limits<T>::infinity()) return "miss";
    const double entry = double(T(dist - 1e18)), exit = double(T(dist + 1e18));
    if (h.id == 0 && std::fabs(double(h.t) - entry) <= 1e-6 * entry) return "entry";
    if (h.id == 0 && std::fabs(double(h.t) - exit) <= 1e-6 * exit) return "EXIT ROOT";
    return "id " + std::to_string(h.id) + " t " + std::to_string(double(h.t));
}

template <class T>
void named(const stiff::SingleRay& c, double dist, bool float_may_miss) {
    for (const auto q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook}) {
        for (const auto& a : stiff::answers_everywhere<T>(c, q)) {
            const std::string what = classify(a.hit, dist);
            SCOPED_TRACE(a.where + (q == lanecast::Quadratic::stable ? " stable" : " textbook"));
            if (sizeof(T) == sizeof(float) && float_may_miss)
                EXPECT_TRUE(what == "entry" || what == "miss") << what;
            else
                EXPECT_EQ(what, "entry");
        }
    }
}

// Along the z axis from 3e19: f² = 9e38 overflows float. Every path, including the
// orthographic fast path and the renderer (which never squares fz), and both formulations.
TEST(Overflow, AxisRayGivesMissOrEntryRoot) {
    stiff::SingleRay c{{big_sphere()}, {0, 0, 3e19, 0, 0, -1}, lanecast::ViewPlane{1, 1, 1, 1, 3e19}, 0};
    named<float>(c, 3e19, true);
    named<double>(c, 3e19, false);
}

// An oblique ray (the general solve, f·d not exact) from 2.5e19 away.
TEST(Overflow, ObliqueRayGivesMissOrEntryRoot) {
    const double d = 1 / std::sqrt(3.0), dist = 2.5e19;
    stiff::SingleRay c{{big_sphere()}, {dist * d, dist * d, dist * d, -d, -d, -d}, {}, 0};
    named<float>(c, dist, true);
    named<double>(c, dist, false);
}

// The exit roots of one evaluation: every ray judged kExitRoot, except, for textbook, the rays
// inside its cancellation band (RootGeometry::cancels), where b² − 4ac is below its own rounding
// error and either root may come out. `excused` counts those.
template <class T>
std::vector<std::string> exit_roots(const numerics::ReferencedFamily<T>& rf, const numerics::FamilyHits<T>& hits,
                                    lanecast::Quadratic q, std::size_t& excused) {
    std::vector<std::string> out;
    for (std::size_t k = 0; k < rf.refs.size(); ++k)
        for (std::size_t i = 0; i < hits[k].size(); ++i) {
            const numerics::Verdict v = numerics::judge(rf.refs[k], i, hits[k][i]);
            if ((v.hard & numerics::kExitRoot) == 0) continue;
            if (q == lanecast::Quadratic::textbook && rf.refs[k].winners()[i].cancels) ++excused;
            else out.push_back("case " + std::to_string(k) + ": " + numerics::describe(rf.refs[k], i, hits[k][i], v));
        }
    return out;
}

// The overflow family, both formulations: no exit root, but for textbook inside its
// cancellation band. Seeds 10 and 26 (tests/seed_sweep) each drew one textbook ray in that
// band (seed 10: |f| = 8.2e18, so nothing overflows, b² = 2.7e38 just below float's range, and
// a(r² − l²)/(f·d)² ≈ 1e-8 < 16u): its discriminant is rounding noise, so it returned a root
// nearer the exit than the entry. That is textbook's documented loss (the family matrix counts
// it, stiff_bounds.cpp), not a breach of the overflow contract of docs/design.md §6, which
// holds: no exit root from stable anywhere, none from textbook outside the band. Prints how
// often float answers with the entry root rather than a miss (measured, stable: general 0 of
// 588 hits, coherent 56 of 579, ortho-coherent all 2200).
TEST(Overflow, FamilyNeverReturnsTheExitRoot) {
    const numerics::FamilyInfo& info = *numerics::find_family("overflow");
    for (const numerics::Mode mode : info.modes) {
        std::string error;
        const auto* rf = stiff::referenced<float>(info, mode, error);
        ASSERT_NE(rf, nullptr) << error;
        for (const auto q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook})
            for (const numerics::Path path : numerics::kAllPaths) {
                if (!numerics::applicable(path, mode)) continue;
                SCOPED_TRACE(std::string(numerics::to_string(mode)) + " " + numerics::to_string(path) + " " +
                             stiff::to_string(q) + " seed " + std::to_string(stiff::family_seed(info.name, mode)));
                numerics::FamilyHits<float> hits;
                const auto s = numerics::evaluate<float>(*rf, q, lanecast::Isa::best, path, &hits);
                ASSERT_TRUE(s.has_value()) << s.error();
                std::size_t excused = 0;
                const std::vector<std::string> bad = exit_roots(*rf, hits, q, excused);
                EXPECT_TRUE(bad.empty()) << bad.size() << " exit roots, the first: " << bad.front();
                std::printf("[overflow] float %-8s %-15s %-8s entry roots %zu, allowed misses %zu, textbook band "
                            "exit roots %zu, of %zu rays\n",
                            numerics::to_string(mode), numerics::to_string(path), stiff::to_string(q), s->compared,
                            s->ambiguous, excused, s->rays);
            }
    }
}

}  // namespace
