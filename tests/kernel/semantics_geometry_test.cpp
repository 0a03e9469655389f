// HitGeometry (docs/design.md §4): hit point and unit outward normal of each lane's winner only,
// NaN on misses; exact for the named cases, consistent for random rays.
#include "named_cases.hpp"
#include "packets.hpp"

#include <bound_report.hpp>

#include <algorithm>
#include <cmath>

namespace lctest {
namespace {

using lanecast::Ray;
using lanecast::Scene;

template <class T>
class SemanticsGeometry : public ::testing::Test {};
TYPED_TEST_SUITE(SemanticsGeometry, RealTypes, RealTypeNames);

struct Expected3 {
    double px, py, pz, nx, ny, nz;
};

template <class T>
void expect_lane(const lanecast::HitGeometry<T>& g, int l, const Expected3& e, const std::string& where) {
    EXPECT_EQ(g.px[l], T(e.px)) << where;
    EXPECT_EQ(g.py[l], T(e.py)) << where;
    EXPECT_EQ(g.pz[l], T(e.pz)) << where;
    EXPECT_EQ(g.nx[l], T(e.nx)) << where;
    EXPECT_EQ(g.ny[l], T(e.ny)) << where;
    EXPECT_EQ(g.nz[l], T(e.nz)) << where;
}

template <class T>
void expect_nan(const lanecast::HitGeometry<T>& g, int l, const std::string& where) {
    for (const T v : {g.px[l], g.py[l], g.pz[l], g.nx[l], g.ny[l], g.nz[l]}) EXPECT_TRUE(std::isnan(v)) << where;
}

// The winner's geometry, not a loser's: the tilted plane and the sphere tie at t = 4.
TYPED_TEST(SemanticsGeometry, ExactForNamedCases) {
    using T = TypeParam;
    const double h = 1 / std::sqrt(2.0);
    struct Case {
        const char* name;
        std::vector<ObjectDesc> objects;
        Ray<T> ray;
        Expected3 want;
    };
    const std::vector<Case> cases = {
        {"tangent", {sphere({0, 0, 0}, 1)}, {1, 0, 5, 0, 0, -1}, {1, 0, 0, 1, 0, 0}},
        {"inside: far side", {sphere({0, 0, 0}, 2)}, {0, 0, 1, 0, 0, 1}, {0, 0, 2, 0, 0, 1}},
        {"tie, sphere first: sphere normal", {sphere({0, 0, 0}, 1), plane({0, 0, 1}, {0, 1, 1})}, {0, 0, 5, 0, 0, -1},
         {0, 0, 1, 0, 0, 1}},
        {"tie, plane first: plane normal", {plane({0, 0, 1}, {0, 1, 1}), sphere({0, 0, 0}, 1)}, {0, 0, 5, 0, 0, -1},
         {0, 0, 1, 0, h, h}},
        {"plane normal normalized", {plane({0, 0, -2}, {0, 0, 8})}, {3, 4, 2, 0, 0, -0.5}, {3, 4, -2, 0, 0, 1}},
    };
    for_each_config([&](const Config& config) {
        for (const Case& c : cases) {
            SCOPED_TRACE(c.name);
            auto scene = builder_for(c.objects, config).build();
            ASSERT_TRUE(scene.has_value()) << scene.error();
            for (int p = 0; p < 8; ++p) {
                Ray<T> rays[8];
                for (int l = 0; l < 8; ++l) rays[l] = l == p ? c.ray : Ray<T>{100, 100, 100, 0, 0, 1};  // misses
                lanecast::HitPacket<T> hits = garbage_hits<T>();
                lanecast::HitGeometry<T> g{};
                ASSERT_EQ(scene->intersect(pack(rays), hits, lanecast::kAllLanes, &g), lanecast::Status::ok);
                for (int l = 0; l < 8; ++l) {
                    const std::string where = "lane " + std::to_string(l) + " (case in lane " + std::to_string(p) + ")";
                    if (l == p) expect_lane(g, l, c.want, where);
                    else expect_nan(g, l, where);
                }
                const auto coherent = pack_coherent(rays, c.ray.dx, c.ray.dy, c.ray.dz);
                lanecast::HitGeometry<T> gc{};
                ASSERT_EQ(scene->intersect(coherent, hits, lanecast::LaneMask(1u << p), &gc), lanecast::Status::ok);
                expect_lane(gc, p, c.want, "CoherentPacket lane " + std::to_string(p));
                for (int l = 0; l < 8; ++l)
                    if (l != p) expect_nan(gc, l, "CoherentPacket inactive lane " + std::to_string(l));
            }
        }
    });
}

// The normal (p − c)/r is unit length exactly as far as the hit point p lies on the sphere:
// |n| − 1 = (|p − c| − r)/r. Stable puts p within a few u·(S + |c|)/r of the surface. Textbook's
// b² − 4ac carries an error of ~u·b² = 4u(f·d)², which moves p off the surface by up to
// u·|f|²/r (docs/design.md §12), so its |n| − 1 also grows as u·(|f|/r)²: seeds 9, 12, 18, 22
// and 23 (small spheres seen from afar, (S + 20)/r ≈ 120–270) showed up to 7.1e-4 in float and
// 1.0e-12 in double, past a tolerance linear in S/r; the reference's normal is the same
// (semantics_geometry_oracle_test.cpp). Not a kernel bug: textbook's documented error.
// Measured max of ||n| − 1| / unit over seeds 1..30 (tests/seed_sweep): stable 0.92 (float),
// 0.60 (double); textbook 1.35, 1.30. The point, component and plane tolerances below are
// a-priori rounding bounds of the few operations between t and them, not measured ones.
constexpr double kUnitNormalStable = 2, kUnitNormalTextbook = 4;

// The unit of ||n| − 1| for a ray from o with scale S = |o| + t|d| against sphere s.
double unit_normal_unit(double u, double S, const lanecast::SphereDesc& s, double f, bool textbook) {
    const double q = f / s.radius;
    return u * (1 + (S + 20) / s.radius + (textbook ? q * q : 0));
}

// For random rays: misses are NaN; a winner's point lies on it, its normal is unit length and
// outward; asking for geometry does not change the hits.
TYPED_TEST(SemanticsGeometry, ConsistentForRandomRays) {
    using T = TypeParam;
    const double u = std::numeric_limits<T>::epsilon();
    for_each_config([&](const Config& config) {
        const bool textbook = config.quadratic == lanecast::Quadratic::textbook;
        const double unit_bound = textbook ? kUnitNormalTextbook : kUnitNormalStable;
        double worst_unit_normal = 0;
        Rng rng(test_seed());
        const auto objects = random_objects(rng, 9, Mix::mixed);
        auto scene = builder_for(objects, config).build();
        ASSERT_TRUE(scene.has_value()) << scene.error();
        for (int k = 0; k < 200; ++k) {
            Ray<T> rays[8];
            for (auto& r : rays) r = to_real<T>(random_ray(rng, *scene));
            lanecast::HitPacket<T> plain = garbage_hits<T>(), hits = garbage_hits<T>();
            lanecast::HitGeometry<T> g{};
            ASSERT_EQ(scene->intersect(pack(rays), plain), lanecast::Status::ok);
            ASSERT_EQ(scene->intersect(pack(rays), hits, lanecast::kAllLanes, &g), lanecast::Status::ok);
            for (int l = 0; l < 8; ++l) {
                const std::string where = "packet " + std::to_string(k) + " lane " + std::to_string(l) + " seed " +
                                          std::to_string(test_seed());
                EXPECT_EQ(hits.id[l], plain.id[l]) << where;
                EXPECT_EQ(hits.t[l], plain.t[l]) << where;
                const int id = hits.id[l];
                if (id < 0) {
                    expect_nan(g, l, where);
                    continue;
                }
                const double nx = g.nx[l], ny = g.ny[l], nz = g.nz[l];
                const double scale = std::fabs(rays[l].ox) + std::fabs(rays[l].oy) + std::fabs(rays[l].oz) +
                                     std::fabs(double(hits.t[l])) * std::sqrt(double(rays[l].dx) * rays[l].dx +
                                                                              double(rays[l].dy) * rays[l].dy +
                                                                              double(rays[l].dz) * rays[l].dz);
                if (scene->is_sphere(id)) {
                    const lanecast::SphereDesc s = scene->sphere(id);
                    const double tol = 16 * u * (1 + (scale + 20) / s.radius);
                    const double f = std::hypot(double(rays[l].ox) - T(s.center.x), double(rays[l].oy) - T(s.center.y),
                                                double(rays[l].oz) - T(s.center.z));
                    const double unit_error = std::fabs(std::sqrt(nx * nx + ny * ny + nz * nz) - 1) /
                                              unit_normal_unit(u, scale, s, f, textbook);
                    worst_unit_normal = std::max(worst_unit_normal, unit_error);
                    EXPECT_LE(unit_error, unit_bound) << where << ": ||n| - 1| in units";
                    EXPECT_NEAR(nx, (double(g.px[l]) - T(s.center.x)) / T(s.radius), tol) << where;
                    EXPECT_NEAR(ny, (double(g.py[l]) - T(s.center.y)) / T(s.radius), tol) << where;
                    EXPECT_NEAR(nz, (double(g.pz[l]) - T(s.center.z)) / T(s.radius), tol) << where;
                } else {
                    const lanecast::PlaneDesc p = scene->plane(id);
                    EXPECT_EQ(g.nx[l], T(p.normal.x)) << where;
                    EXPECT_EQ(g.ny[l], T(p.normal.y)) << where;
                    EXPECT_EQ(g.nz[l], T(p.normal.z)) << where;
                    const double off = (g.px[l] - p.point.x) * p.normal.x + (g.py[l] - p.point.y) * p.normal.y +
                                       (g.pz[l] - p.point.z) * p.normal.z;
                    EXPECT_NEAR(off, 0, 16 * u * (scale + 30)) << where;
                }
                EXPECT_NEAR(double(g.px[l]), rays[l].ox + double(hits.t[l]) * rays[l].dx, 4 * u * scale) << where;
            }
        }
        lanecast::bounds::report_bound(std::string("geometry unit-normal ") + precision_name<T>() + " " + describe(config),
                                       worst_unit_normal, unit_bound);
    });
}

}  // namespace
}  // namespace lctest
