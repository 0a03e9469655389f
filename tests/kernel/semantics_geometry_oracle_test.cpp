// HitGeometry against scalar_ref's ShadeRec (hit point o + t d and normal of the winner) on every
// entry point that writes geometry: RayPacket and CoherentPacket, with the sweep's partial masks,
// a NaN-origin lane in some packets (a miss with NaN geometry that must not disturb its
// neighbours) and lanes whose direction is scaled by 2^-k so that d·d is not a normal number
// (the kernel rescales them, docs/design.md §8: the hit point and normal do not depend on |d|, and
// t·2^-k must match the unscaled ray's t within the general bounds).
#include "equivalence_bounds.hpp"
#include "packets.hpp"
#include "sweep.hpp"

#include <bound_report.hpp>

#include <cmath>
#include <limits>

namespace lctest {
namespace {

using lanecast::Ray;
using lanecast::Scene;

template <class T>
class GeometryOracle : public ::testing::Test {};
TYPED_TEST_SUITE(GeometryOracle, RealTypes, RealTypeNames);

constexpr int kPackets = 120;

// Geometry errors outside the band, in units of u = ε/2 of T: hit point |Δp| / (u·S) and normal
// |Δn|·r / (u·S) with S = |o| + t|d| + |c| + r (plane normals must be identical). Maxima over
// seeds 1..30 (tests/seed_sweep): float stable packet 21.6 / 21.3 (point / normal), coherent
// 11.5 / 11.4; double stable ≤ 6.9; textbook ≤ 1.8 — one bound for all, 3× the largest. The t of
// rescaled lanes is held to the general bound of the same solve (measured ≤ 26 ulp in float,
// ≤ 8 in double, 1 textbook; a few hundred lanes per sweep sample the tail less deeply).
constexpr double kPointBound = 64, kNormalBound = 64;

// 2^-k that makes d·d subnormal or zero for |d| ~ 1 (float: 2^-70, double: 2^-540).
template <class T>
constexpr T kTiny = sizeof(T) == sizeof(float) ? T(0x1p-70) : T(0x1p-540);

template <class T>
double norm3(T x, T y, T z) {
    return std::sqrt(double(x) * x + double(y) * y + double(z) * z);
}

struct Errors {
    double point = 0, normal = 0, rescaled_t = 0;
    long compared = 0, rescaled = 0, nan_lanes = 0;
};

template <class T>
void check_lane(Errors& e, const scalar_ref::World<T>& ref, const Oracle<T>& oracle, const Ray<T>& ray, bool nan_lane,
                bool scaled, const lanecast::HitPacket<T>& h, const lanecast::HitGeometry<T>& g, int l,
                const std::string& where) {
    if (nan_lane) {
        ++e.nan_lanes;
        EXPECT_EQ(h.id[l], -1) << where << ": NaN origin";
        for (const T v : {g.px[l], g.py[l], g.pz[l], g.nx[l], g.ny[l], g.nz[l]}) EXPECT_TRUE(std::isnan(v)) << where;
        return;
    }
    if (oracle.ambiguous(ray)) return;
    const scalar_ref::ShadeRec<T> sr =
        ref.hit_bare_bones_objects(scalar_ref::Ray<T>({ray.ox, ray.oy, ray.oz}, {ray.dx, ray.dy, ray.dz}));
    ASSERT_EQ(h.id[l], sr.object_id) << where << " " << show(ray);
    if (sr.object_id < 0) return;
    ++e.compared;
    const double u = std::numeric_limits<T>::epsilon() / 2;
    const double t = double(scaled ? h.t[l] * kTiny<T> : h.t[l]);
    if (scaled) {
        ++e.rescaled;
        e.rescaled_t = std::max(e.rescaled_t, double(ulp_distance(T(t), sr.t)));
    }
    double r = 0, c = 0;
    if (const auto* s = dynamic_cast<const scalar_ref::Sphere<T>*>(ref.objects[std::size_t(sr.object_id)].get()))
        r = double(s->get_radius()), c = norm3(s->get_center().x, s->get_center().y, s->get_center().z);
    const double S = norm3(ray.ox, ray.oy, ray.oz) + std::fabs(t) * norm3(ray.dx, ray.dy, ray.dz) + c + r;
    const double dp = norm3(g.px[l] - sr.local_hit_point.x, g.py[l] - sr.local_hit_point.y, g.pz[l] - sr.local_hit_point.z);
    const double dn = norm3(g.nx[l] - sr.normal.x, g.ny[l] - sr.normal.y, g.nz[l] - sr.normal.z);
    e.point = std::max(e.point, dp / (u * S));
    if (r > 0) e.normal = std::max(e.normal, dn * r / (u * S));
    else EXPECT_EQ(dn, 0) << where << ": a plane's normal is the scene's";
}

template <class T>
void sweep_geometry(const Config& c, bool coherent, Errors& e) {
    for_each_sweep_scene(c, [&](const Scene& scene, Rng& rng) {
        const Oracle<T> oracle(scene, c.quadratic);
        const auto ref = make_ref_world<T, T>(scene, c.quadratic);
        for (int k = 0; k < kPackets; ++k) {
            Ray<T> rays[8];
            const int nan_lane = k % 3 == 0 ? (k / 3) % 8 : -1;
            const bool scale_all = k % 4 == 1;  // coherent: the shared direction; packet: every other lane
            if (coherent) {
                const lanecast::Vec3 u = rng.unit_vector();
                const double len = rng.log_uniform(0.1, 10);
                const lanecast::Vec3 d{u.x * len, u.y * len, u.z * len};
                for (auto& r : rays) {
                    const lanecast::Vec3 o = random_origin(rng, scene, d);
                    r = {T(o.x), T(o.y), T(o.z), T(d.x), T(d.y), T(d.z)};
                }
            } else {
                for (auto& r : rays) r = to_real<T>(random_ray(rng, scene));
            }
            Ray<T> cast[8];
            for (int l = 0; l < 8; ++l) {
                cast[l] = rays[l];
                const bool scaled = scale_all && (coherent || l % 2 == 0);
                if (scaled) cast[l].dx *= kTiny<T>, cast[l].dy *= kTiny<T>, cast[l].dz *= kTiny<T>;
                if (l == nan_lane) cast[l].ox = std::numeric_limits<T>::quiet_NaN();
            }
            const lanecast::LaneMask mask = sweep_mask(rng, k);
            lanecast::HitPacket<T> h = garbage_hits<T>();
            lanecast::HitGeometry<T> g{};
            const lanecast::Status st =
                coherent ? scene.intersect(pack_coherent(cast, cast[0].dx, cast[0].dy, cast[0].dz), h, mask, &g)
                         : scene.intersect(pack(cast), h, mask, &g);
            ASSERT_EQ(st, lanecast::Status::ok);
            for (int l = 0; l < 8; ++l) {
                const std::string where = std::string(coherent ? "coherent" : "packet") + " " + std::to_string(k) +
                                          " mask " + std::to_string(mask) + " lane " + std::to_string(l);
                if (!((mask >> l) & 1u)) {
                    check_inactive(h.t[l], h.id[l], where);
                    continue;
                }
                const bool scaled = scale_all && (coherent || l % 2 == 0);
                check_lane(e, *ref, oracle, rays[l], l == nan_lane, scaled, h, g, l, where);
            }
        }
    });
}

TYPED_TEST(GeometryOracle, PointsAndNormalsMatchScalarRefOnEveryEntryPoint) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        for (const bool coherent : {false, true}) {
            Errors e;
            sweep_geometry<T>(c, coherent, e);
            const std::string label = std::string("geometry ") + (coherent ? "coherent " : "packet ") +
                                      precision_name<T>() + " quadratic=" + name(c.quadratic);
            std::printf("[measured] %s %s: compared=%ld rescaled=%ld nan=%ld point=%.3g normal=%.3g rescaled_t=%.3g ulp\n",
                        label.c_str(), describe(c).c_str(), e.compared, e.rescaled, e.nan_lanes, e.point, e.normal,
                        e.rescaled_t);
            lanecast::bounds::report_bound(label + " point", e.point, kPointBound);
            lanecast::bounds::report_bound(label + " normal", e.normal, kNormalBound);
            const double t_bound = general_bounds<T>(c.quadratic).max;
            lanecast::bounds::report_bound(label + " rescaled_t", e.rescaled_t, t_bound);
            EXPECT_LE(e.point, kPointBound) << label;
            EXPECT_LE(e.normal, kNormalBound) << label;
            EXPECT_LE(e.rescaled_t, t_bound) << label << ": t of a rescaled lane";
            EXPECT_GT(e.compared, 1000) << label;
            EXPECT_GT(e.rescaled, 100) << label;
        }
    });
}

}  // namespace
}  // namespace lctest
