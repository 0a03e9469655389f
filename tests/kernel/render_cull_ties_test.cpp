// The culled render against the per-view binning and the unbinned reference (render_cull_support.hpp)
// at depth near-ties with a tile's depth bound: a carpet of spheres at one depth, with
// contenders a few ulps nearer or farther, or exactly tied, in both id orders, where the
// expected frame is combined from renders of groups of objects that cannot interact; and depth
// bounds at their limits: a sphere ahead on an axis (a tight box near bound) within a float's
// resolution of a backdrop, and spheres whose boxes' distance overflows float.
#include "render_cull_support.hpp"
#include "ulp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace lctest {
namespace cull {

// ---------------------------------------------------------------------------------------------
// Depth near-ties at the depth bound

/// How many T values a lies above b (negative: below); a large value if only one is finite.
template <class T>
long signed_ulps(T a, T b) {
    if (!std::isfinite(a) || !std::isfinite(b)) return a == b ? 0 : std::numeric_limits<long>::max();
    const long d = long(ulp_distance(a, b));
    return a >= b ? d : -d;
}

/// The frame of `objects` alone, unbinned: what each of them gives at every pixel when no other
/// object is there (ids are indices into `objects`).
Frame alone(const std::vector<ObjectDesc>& objects, const CullView& v, Precision p, Quadratic q) {
    auto scene = builder_for(objects, {lanecast::Isa::best, q}).accel(lanecast::Accel::none).build();
    EXPECT_TRUE(scene.has_value()) << scene.error();
    return scene.has_value() ? render_view(*scene, v, p, false, 1) : Frame{};
}

/// Pixel by pixel, the nearer of `into` and `f` (on equal t the lower id), f's ids mapped through
/// ids: what a scene holding both groups shows, as no root depends on the other objects.
void combine(Frame& into, const Frame& f, const std::vector<int>& ids) {
    for (std::size_t i = 0; i < into.id.size(); ++i) {
        if (f.id[i] < 0) continue;
        const int id = ids[std::size_t(f.id[i])];
        if (into.id[i] < 0 || f.t[i] < into.t[i] || (f.t[i] == into.t[i] && id < into.id[i])) into.id[i] = id, into.t[i] = f.t[i];
    }
}

/// The carpet: one sphere on every pixel's ray whose near root there is about t0 (a quarter of
/// a pixel across, so it reaches no other pixel), so every tile's depth bound ends at ~t0; decoys
/// between the pixels' rays (at every other corner), nearer (they pull the carpet's nodes ahead in a front-to-back walk
/// and are hit by no ray); contenders at a dozen pixels, on tile edges and inside tiles, whose
/// roots there lie a few ulps before or after the carpet's, or exactly on it, in three shapes: a
/// large sphere (its box in other nodes, entered just at its root), a copy of the carpet's sphere
/// moved along the ray, and an exact duplicate; and a surface tied with the carpet everywhere
/// (orthographic: a plane parallel to the view plane at t0; pinhole: a sphere centred on the
/// eye, radius t0, hit from inside). Behind the carpet, a second one, 3·10^−4 farther: its bounds
/// lie just beyond every root in front of them (a bound taken from it for a later, nearer sphere,
/// as from a depth bucket's last entry instead of its first, drops that sphere). Two anchors, one
/// between the pixels' rays at distance 0.5 and one at 8192 behind the carpet, spread the
/// spheres' depths so that the pinhole binning's depth buckets (4096 between the nearest and
/// the farthest) are ~2 wide: the carpets, 32 away, share one.
template <class T>
struct TieScene {
    CullView view;
    std::vector<ObjectDesc> carpet, backing, decoys, anchors, contenders;
    ObjectDesc surface;
    std::vector<long> offsets;  ///< per contender, its root's T-ulps from the carpet's at its pixel
    std::vector<std::size_t> pixels;  ///< per contender
};

enum class Shape { big, moved, duplicate };

template <class T>
TieScene<T> tie_scene(const CullView& v, Quadratic q) {
    constexpr Precision p = precision_of<T>();
    const double t0 = 32, rc = 0.25 * footprint(v, t0);
    TieScene<T> s;
    s.view = v;
    for (int r = 0; r < v.vp.vres; ++r)
        for (int c = 0; c < v.vp.hres; ++c) {
            s.carpet.push_back(sphere(point_at(exact_ray(v, r, c), t0 + rc), rc));
            s.backing.push_back(sphere(point_at(exact_ray(v, r, c), t0 + 3e-4 + rc), rc));
        }
    for (int r = 0; r <= v.vp.vres; r += 2)
        for (int c = 0; c <= v.vp.hres; c += 2) {
            const double t = 0.85 * t0, rd = 0.2 * footprint(v, t);
            s.decoys.push_back(sphere(point_at(view_ray(v, r - 0.5, c - 0.5), t + rd), rd));
        }
    const int V = v.vp.vres, H = v.vp.hres;
    s.anchors = {sphere(point_at(view_ray(v, V / 2 - 0.5, H / 2 - 0.5), 0.5 + 0.2 * footprint(v, 0.5)), 0.2 * footprint(v, 0.5)),
                 sphere(point_at(exact_ray(v, V / 2, H / 2), 8192 + 4), 4)};
    const Frame carpet = alone(s.carpet, v, p, q);
    const int spots[][2] = {{0, 0}, {7, 7}, {8, 8}, {15, 16}, {16, 15}, {17, 31}, {31, 32}, {32, 39}, {35, 24}, {20, 20}, {16, 8}, {8, 16}};
    const std::pair<Shape, long> plan[] = {{Shape::big, -1}, {Shape::big, 0},   {Shape::big, 1},       {Shape::moved, 0},
                                           {Shape::duplicate, 0}, {Shape::big, -2}, {Shape::big, 2}, {Shape::moved, -2},
                                           {Shape::moved, 2},  {Shape::duplicate, 0}, {Shape::big, 0}, {Shape::big, -1}};
    for (std::size_t k = 0; k < std::size(spots); ++k) {
        const int r = spots[k][0], c = spots[k][1];
        if (r >= V || c >= H) continue;
        const std::size_t i = pixel_index(v, r, c);
        const T here = T(carpet.t[i]);
        const auto [shape, target] = plan[k];
        const lanecast::Ray<double> ray = exact_ray(v, r, c);
        std::function<ObjectDesc(int)> make;
        if (shape == Shape::big) {
            const double R0 = 16 * footprint(v, t0);
            const Vec3 centre = point_at(ray, double(here) + R0);
            make = [centre, R0](int j) { return sphere(centre, double(step_ulps(T(R0), j))); };
        } else if (shape == Shape::moved) {
            const ObjectDesc& own = s.carpet[i];
            const Vec3 cc = own.sphere.center;
            const double big = std::max({std::fabs(cc.x), std::fabs(cc.y), std::fabs(cc.z)});
            const double ulp = double(std::nextafter(T(big), std::numeric_limits<T>::infinity()) - T(big));
            make = [own, ray, ulp](int j) { return sphere(axpy(own.sphere.center, 0.5 * ulp * j, direction_of(ray)), own.sphere.radius); };
        } else {
            make = [own = s.carpet[i]](int) { return own; };
        }
        // The first of make(0), make(±1), ... whose root lies `target` ulps from the carpet's, or
        // the nearest (moved copies from ±1 on: make(0) would be the carpet's own sphere).
        const int j0 = shape == Shape::moved ? 1 : 0;
        ObjectDesc best = make(j0);
        long best_off = signed_ulps(T(alone({best}, v, p, q).t[i]), here);
        for (int j = 1; j <= 24 && best_off != target; ++j)
            for (const int sj : {j, -j}) {
                const ObjectDesc o = make(sj);
                const long off = signed_ulps(T(alone({o}, v, p, q).t[i]), here);
                if (std::labs(off - target) < std::labs(best_off - target)) best = o, best_off = off;
                if (best_off == target) break;
            }
        s.contenders.push_back(best), s.offsets.push_back(best_off), s.pixels.push_back(i);
    }
    if constexpr (sizeof(T) == sizeof(double)) {
        // Double roots a quarter, a half or one float ulp before or after the carpet's: the BVH's
        // boxes are float for both precisions, rounded outward, and a box or bound rounded to
        // nearest instead would cull these.
        const int more[][2] = {{4, 4}, {12, 27}, {24, 12}, {28, 36}, {3, 19}, {33, 5}};
        const int quarters[] = {-4, -2, -1, 1, 2, 4};
        for (std::size_t k = 0; k < std::size(more); ++k) {
            const int r = more[k][0], c = more[k][1];
            if (r >= V || c >= H) continue;
            const std::size_t i = pixel_index(v, r, c);
            const double here = carpet.t[i], R0 = 16 * footprint(v, t0);
            const double quarter = 0.25 * double(std::nextafter(float(here), INFINITY) - float(here));
            s.contenders.push_back(sphere(point_at(exact_ray(v, r, c), here + R0), R0 + quarters[k] * quarter));
            s.offsets.push_back(signed_ulps(alone({s.contenders.back()}, v, p, q).t[i], here));
            s.pixels.push_back(i);
        }
    }
    if (v.pinhole()) {
        s.surface = sphere(v.camera.pinhole.eye, t0);
    } else {
        s.surface = plane({0, 0, v.vp.zw - t0}, {0, 0, 1});
    }
    return s;
}

/// One arrangement of a TieScene: contenders before or after the carpet (lower or higher ids), with
/// or without the tied surface (at a middle id of the carpet), and the frame it must give.
struct TieCase {
    CullCase cs;
    Frame expected;
};

template <class T>
TieCase tie_case(const TieScene<T>& s, Quadratic q, bool contenders_first, bool surface) {
    constexpr Precision p = precision_of<T>();
    TieCase out;
    std::vector<ObjectDesc>& o = out.cs.objects;
    std::vector<int> carpet_ids, backing_ids, contender_ids;
    int surface_id = -1;
    auto add_contenders = [&] {
        for (const ObjectDesc& c : s.contenders) contender_ids.push_back(int(o.size())), o.push_back(c);
    };
    if (contenders_first) add_contenders();
    for (std::size_t i = 0; i < s.carpet.size(); ++i) {
        if (surface && i == s.carpet.size() / 2) surface_id = int(o.size()), o.push_back(s.surface);
        carpet_ids.push_back(int(o.size())), o.push_back(s.carpet[i]);
    }
    for (const ObjectDesc& b : s.backing) backing_ids.push_back(int(o.size())), o.push_back(b);
    o.insert(o.end(), s.decoys.begin(), s.decoys.end());
    std::vector<int> anchor_ids;
    for (const ObjectDesc& a : s.anchors) anchor_ids.push_back(int(o.size())), o.push_back(a);
    if (!contenders_first) add_contenders();
    out.cs.view = s.view;
    out.cs.name = std::string("near-ties, contenders ") + (contenders_first ? "first" : "last") +
                  (surface ? ", with a surface tied with the carpet" : "");
    // The expected frame, group by group: the carpet's spheres reach only their own pixels, the
    // second carpet's, the contenders and the surface are combined in, and the decoys are hit by
    // no ray.
    out.expected = alone(s.carpet, s.view, p, q);
    for (std::int32_t& id : out.expected.id)
        if (id >= 0) id = carpet_ids[std::size_t(id)];
    combine(out.expected, alone(s.backing, s.view, p, q), backing_ids);
    combine(out.expected, alone(s.anchors, s.view, p, q), anchor_ids);
    combine(out.expected, alone(s.contenders, s.view, p, q), contender_ids);
    if (surface) combine(out.expected, alone({s.surface}, s.view, p, q), {surface_id});
    EXPECT_EQ(hits_in(alone(s.decoys, s.view, p, q)), 0) << "the decoys must lie between the pixels' rays";
    out.expected.rgb.clear();
    return out;
}

template <class T>
class RenderCullTies : public ::testing::Test {};
TYPED_TEST_SUITE(RenderCullTies, RealTypes, RealTypeNames);

TYPED_TEST(RenderCullTies, NearTiesAtTheDepthBoundGoToTheNearerOrLowerId) {
    using T = TypeParam;
    const CullView views[] = {
        ortho_view(40, 36, 1, 100),
        pinhole_view(40, 36, 1, {{3, -2, 50}, {3, -2, 0}, {0, 1, 0}, 40, 1}),
    };
    Tally tally;
    int k = 0;
    for (const CullView& v : views) {  // not sanitized_view: the contenders' pixels and radii are tuned to these
        for (const Quadratic q : {Quadratic::stable, Quadratic::textbook}) {
            const TieScene<T> s = tie_scene<T>(v, q);
            // The construction: contenders exactly tied, and some one or two T values before and
            // after (the textbook solve's roots near t0 can be two ulps apart: no root lies at ±1).
            const std::set<long> offsets(s.offsets.begin(), s.offsets.end());
            EXPECT_EQ(offsets.count(0), 1u) << view_label(v) << " " << name(q) << ": no contender tied with the carpet";
            EXPECT_TRUE(offsets.count(-1) + offsets.count(-2) > 0) << view_label(v) << " " << name(q) << ": none 1 or 2 ulps nearer";
            EXPECT_TRUE(offsets.count(1) + offsets.count(2) > 0) << view_label(v) << " " << name(q) << ": none 1 or 2 ulps farther";
            if (q == Quadratic::stable) {
                EXPECT_TRUE(offsets.count(-1) > 0 && offsets.count(1) > 0) << view_label(v) << ": none exactly 1 ulp off";
            }
            std::ostringstream got;
            for (const long off : s.offsets) got << ' ' << off;
            std::printf("[cull] near-ties %s %s %s: contenders at ulps%s from the carpet\n", precision_name<T>(),
                        v.pinhole() ? "pinhole" : "orthographic", name(q), got.str().c_str());
            // Contenders first or last, with or without the tied surface (under a sanitizer two of them).
            const bool arrangements[][2] = {{true, false}, {false, true}, {true, true}, {false, false}};
            for (int a = 0; a < sanitized_count(4, 2); ++a) {
                const bool first = arrangements[a][0], surface = arrangements[a][1];
                const TieCase tc = tie_case<T>(s, q, first, surface);
                const std::string where = "near-tie case " + std::to_string(k++);
                PathRun run;
                run.precisions = {precision_of<T>()}, run.formulations = {q};
                run.threads = kThreads[std::size_t(k) % kThreadCounts], run.reference_isa = std::size_t(k);
                bool once = true;
                compare_paths(tc.cs, run, where, tally, [&](const PathFrames& f, const std::string& what) {
                    if (!once) return;  // the culled and binned frames were compared with it already
                    once = false;
                    EXPECT_EQ(count_differences(f.unbinned, tc.expected, what + ": unbinned vs expected"), 0) << what;
                    for (std::size_t c = 0; c < s.pixels.size() && f.culled.id.size() == tc.expected.id.size(); ++c) {
                        const std::size_t i = s.pixels[c];
                        EXPECT_EQ(f.culled.id[i], tc.expected.id[i])
                            << what << ": contender " << c << " (" << s.offsets[c] << " ulps) at pixel " << i;
                    }
                });
            }
        }
    }
    print_tally("near-ties", tally);
}

// ---------------------------------------------------------------------------------------------
// Depth bounds at their limits

// A sphere straight ahead of the eye along an axis, the origin between them, and a backdrop
// plane a 2^-30 of the distance behind the sphere's front, seen through one pixel: in double,
// the sphere shows. The box's float near bound is tight here (the eye faces the box's side where
// the sphere touches it), while the eye's coordinate rounds half a float away from the sphere
// and the pad, 2^-20 of the coordinates' reach, is barely more than 2^-20 of the distance: the
// near bound's own shrink by 2^-20 must cover its rounding.
TEST(RenderCullDepthLimits, SphereOnAnAxisJustBeforeABackdrop) {
    Tally tally;
    int k = 0, shown = 0;
    for (int axis = 0; axis < 3; ++axis)
        for (const double side : {1.0, -1.0})
            for (const double a : {24.3, 40.1, 57.7, 100.3, 333.3, 1000.7})
                for (const double b : {0.1, 0.5}) {
                    auto on_axis = [&](double x) {
                        Vec3 p{0, 0, 0};
                        (axis == 0 ? p.x : axis == 1 ? p.y : p.z) = side * x;
                        return p;
                    };
                    const float fa = float(a), next = std::nextafter(fa, 2 * fa);
                    const double e = double(fa) + 0.51 * double(next - fa);  // rounds up to `next` in float
                    const double radius = 0.01 * a, centre = b * a, front = e + centre - radius;
                    const Vec3 eye = on_axis(e), up = on_axis(1).x != 0 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
                    CullCase cs;
                    cs.view = pinhole_view(1, 1, 1e-3, {eye, on_axis(0), up, 1, 1});
                    cs.name = "sphere on an axis, eye at " + str(eye) + ", the origin between them";
                    cs.objects = {plane(on_axis(-(front * (1 + 0x1p-30) - e)), on_axis(1)), sphere(on_axis(-centre), radius)};
                    for (const Precision p : {Precision::f32, Precision::f64}) {
                        PathRun run;
                        run.precisions = {p}, run.formulations = {Quadratic::stable}, run.reference_isa = std::size_t(k++);
                        compare_paths(cs, run, "axis case " + std::to_string(k), tally, [&](const PathFrames& f, const std::string&) {
                            if (p == Precision::f64 && f.unbinned.id.size() == 1) shown += f.unbinned.id[0] == 1;
                        });
                    }
                }
    EXPECT_EQ(shown, 3 * 2 * 6 * 2 * int(lanecast::supported_isas().size())) << "the sphere must show in double";
    print_tally("spheres on an axis just before a backdrop", tally);
}

// Spheres 2^65 and more from the eye, in a scene built for double only: the boxes' distance
// squares to +inf in float, and a tile that nothing has hit yet has +inf as its bound too. The
// walk culls only what lies beyond the bound: these spheres must show. And again with a plane
// behind them, whose hits give every tile a finite bound before the walk reaches the spheres:
// their boxes' near bounds must stay finite (the largest axis gap), not +inf, beyond it.
TEST(RenderCullDepthLimits, SpheresWhoseBoxDistanceOverflowsFloat) {
    Tally tally;
    int k = 0;
    for (const double d : {4e19, 1e21, 1e30})
        for (const bool backdrop : {false, true}) {
            CullCase cs;
            cs.view = pinhole_view(32, 24, 1, {{1, 2, 3}, {1.2, 1.9, 2}, {0, 1, 0}, 30, 1});
            cs.view.vp = sanitized_view(cs.view.vp);
            const Basis b = basis_of(cs.view.camera.pinhole);
            const Vec3 ahead = scaled(b.w, -1);
            cs.name = "spheres " + std::to_string(d) + " away" + (backdrop ? ", a plane behind them" : "");
            cs.objects = {sphere(axpy(axpy({1, 2, 3}, d, ahead), 0.2 * d, b.u), 0.15 * d),
                          sphere(axpy(axpy({1, 2, 3}, 2 * d, ahead), -0.4 * d, b.v), 0.3 * d)};
            if (backdrop) cs.objects.push_back(plane(axpy({1, 2, 3}, 5 * d, ahead), b.w));
            cs.precisions = lanecast::Precisions::double_only;
            PathRun run;
            run.precisions = {Precision::f64}, run.formulations = {Quadratic::stable}, run.reference_isa = std::size_t(k++);
            compare_paths(cs, run, "far-away case " + std::to_string(k), tally, [&](const PathFrames& f, const std::string& what) {
                std::set<std::int32_t> seen(f.unbinned.id.begin(), f.unbinned.id.end());
                EXPECT_TRUE(seen.count(0) == 1 && seen.count(1) == 1) << what << ": both spheres must show";
                if (backdrop) {
                    EXPECT_EQ(seen.count(2), 1u) << what << ": the plane must show around them";
                }
            });
        }
    print_tally("spheres beyond float's squared range", tally);
}

}  // namespace cull
}  // namespace lctest
