// Named stiff cases with exact answers, the same on every path, ISA, precision and formulation:
// exact tangency, origins on a surface, an unnormalized ray from inside, a grazing plane,
// roots at and just past epsilon (acceptance is strict), and exact ties (lower id wins).
#include "case_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using lanecast::Vec3;
using stiff::SingleRay;

numerics::Object sphere(Vec3 c, double r) {
    numerics::Object o;
    o.sphere.center = c, o.sphere.radius = r;
    return o;
}

numerics::Object plane(Vec3 a, Vec3 n) {
    numerics::Object o;
    o.is_sphere = false;
    o.plane.point = a, o.plane.normal = n;
    return o;
}

// A view whose pixel (row, col) has origin (col − hres/2 + 0.5, row − vres/2 + 0.5, zw)·s.
lanecast::ViewPlane view(int hres, int vres, double zw, double s = 1) {
    lanecast::ViewPlane v;
    v.hres = hres, v.vres = vres, v.zw = zw, v.pixel_size = s;
    return v;
}

struct Named {
    const char* name;
    SingleRay c;
    int id;     ///< expected id (−1: miss)
    double t;   ///< expected t, exact once rounded to T
};

// 2^-10: an epsilon for which 1 ± ε, (1 ± ε)² − 1 and every root below are exact.
constexpr double kE = 0x1p-10;

// n spheres no ray of these cases can hit, to push the interesting objects to higher ids (ties
// across 8- and 16-lane object blocks).
std::vector<numerics::Object> misses(int n) {
    std::vector<numerics::Object> out;
    for (int i = 0; i < n; ++i) out.push_back(sphere({100.0 + 10 * i, 100, 0}, 1));
    return out;
}

std::vector<numerics::Object> with(std::vector<numerics::Object> a, const std::vector<numerics::Object>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

const Named kCases[] = {
    // The sphere's near root exactly at epsilon on the render path: rejected, the far side wins.
    {"sphere near root at epsilon", {{sphere({0, 0, 0}, 1)}, {0, 0, 1 + kE, 0, 0, -1}, view(1, 1, 1 + kE), 0, kE}, 0, 2 + kE},
    // From inside, the far root exactly at epsilon (near root negative): a miss; 2ε: a hit.
    {"far root at epsilon", {{sphere({0, 0, 0}, 1)}, {0, 0, -1 + kE, 0, 0, -1}, view(1, 1, -1 + kE), 0, kE}, -1, 0},
    {"far root at 2 epsilon", {{sphere({0, 0, 0}, 1)}, {0, 0, -1 + 2 * kE, 0, 0, -1}, view(1, 1, -1 + 2 * kE), 0, kE},
     0, 2 * kE},
    {"far root at epsilon, +x", {{sphere({0, 0, 0}, 1)}, {1 - kE, 0, 0, 1, 0, 0}, {}, 0, kE}, -1, 0},
    // Ties at t = 4 between ids 9 and 13, and 17 (sphere) and 18 (plane): the lower id wins.
    {"tie, ids 9 and 13", {with(with(with(misses(9), {sphere({0, 0, -1}, 2)}), misses(3)), {sphere({0, 0, 0}, 1)}),
                          {0, 0, 5, 0, 0, -1}, view(1, 1, 5), 0}, 9, 4},
    {"tie, ids 17 and 18", {with(with(misses(17), {sphere({0, 0, 0}, 1)}), {plane({0, 0, 1}, {0, 0, 1})}),
                           {0, 0, 5, 0, 0, -1}, view(1, 1, 5), 0}, 17, 4},
    {"tie, plane 20 before sphere 23", {with(with(with(misses(20), {plane({0, 0, 1}, {0, 0, 1})}), misses(2)),
                                            {sphere({0, 0, 0}, 1)}), {0, 0, 5, 0, 0, -1}, view(1, 1, 5), 0}, 20, 4},
    // f = (1, 0, 5): b′ = 5, l = (1, 0, 0), Δ = 0 exactly (textbook: disc = 100 − 100).
    {"tangent", {{sphere({0, 0, 0}, 1)}, {1, 0, 5, 0, 0, -1}, view(3, 1, 5), 2}, 0, 5},
    // 1 + 2^-12 from the centre: outside the band 8u(|f| + r) even in float.
    {"just past tangent", {{sphere({0, 0, 0}, 1)}, {1 + 0x1p-12, 0, 5, 0, 0, -1}, view(3, 1, 5, 1 + 0x1p-12), 2}, -1, 0},
    // On the surface: roots 0 and 2 going in; 0 and −2 going out (no re-hit of the sphere).
    {"surface, inward", {{sphere({0, 0, 0}, 1)}, {0, 0, 1, 0, 0, -1}, view(1, 1, 1), 0}, 0, 2},
    {"surface, outward", {{sphere({0, 0, 0}, 1)}, {0, 0, -1, 0, 0, -1}, view(1, 1, -1), 0}, -1, 0},
    {"surface, outward, oblique", {{sphere({0, 0, 0}, 1)}, {1, 0, 0, 1, 0, 0}, {}, 0}, -1, 0},
    // From the centre along |d| = 2: the far side at t = 1/2.
    {"inside, unnormalized", {{sphere({0, 0, 0}, 1)}, {0, 0, 0, 0, 0, -2}, {}, 0}, 0, 0.5},
    // 2^-20 rad above an axis-aligned plane: t = 1 / 2^-20, exact.
    {"grazing plane", {{plane({0, 0, 0}, {0, 1, 0})}, {0, 1, 0, 1, -0x1p-20, 0}, {}, 0}, 0, 0x1p20},
    // t = epsilon exactly is rejected (epsilon < t, strict); 2·epsilon is accepted.
    {"root at epsilon", {{plane({0, 0, -1e-6}, {0, 0, 1})}, {0, 0, 0, 0, 0, -1}, view(1, 1, 0), 0}, -1, 0},
    {"root at 2 epsilon", {{plane({0, 0, -2e-6}, {0, 0, 1})}, {0, 0, 0, 0, 0, -1}, view(1, 1, 0), 0}, 0, 2e-6},
    // Exact ties at t = 4: the lower id wins, whichever kind it is.
    {"tie, plane first", {{plane({0, 0, 1}, {0, 0, 1}), sphere({0, 0, 0}, 1)}, {0, 0, 5, 0, 0, -1}, view(1, 1, 5), 0}, 0, 4},
    {"tie, sphere first", {{sphere({0, 0, 0}, 1), plane({0, 0, 1}, {0, 0, 1})}, {0, 0, 5, 0, 0, -1}, view(1, 1, 5), 0}, 0, 4},
    {"tie, equal spheres", {{sphere({0, 0, 0}, 1), sphere({0, 0, 0}, 1)}, {0, 0, 5, 0, 0, -1}, view(1, 1, 5), 0}, 0, 4},
};

template <class T>
class NamedCases : public testing::Test {};
using Precisions = testing::Types<float, double>;
TYPED_TEST_SUITE(NamedCases, Precisions);

TYPED_TEST(NamedCases, ExactOnEveryPathIsaAndFormulation) {
    using T = TypeParam;
    for (const Named& n : kCases) {
        for (const auto q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook}) {
            SCOPED_TRACE(std::string(n.name) + (q == lanecast::Quadratic::stable ? " stable" : " textbook"));
            const auto answers = stiff::answers_everywhere<T>(n.c, q);
            EXPECT_GE(answers.size(), 3u);
            for (const auto& a : answers) {
                EXPECT_EQ(a.hit.id, n.id) << a.where << " t=" << a.hit.t;
                if (n.id >= 0) EXPECT_EQ(a.hit.t, T(n.t)) << a.where;
                else EXPECT_EQ(a.hit.t, std::numeric_limits<T>::infinity()) << a.where;
            }
        }
    }
}

}  // namespace
