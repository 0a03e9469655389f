// The culled render against the per-view binning and the unbinned reference (render_cull_support.hpp)
// on named cases with exact expectations: a sphere seen only through a one-pixel gap between
// large spheres in front of it; a grid where every sphere owns a pixel in front of a backdrop;
// and the margins of the box projection and of the leaf test: views far from the origin (the eye
// or zw rounded to float), large disks and a huge sphere grazing a pixel vector's edge.
#include "render_cull_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace lctest {
namespace cull {

// ---------------------------------------------------------------------------------------------
// A sphere seen through a one-pixel gap

/// Four large spheres around pixel (gr, gc), near the eye, that cover every pixel of the view but
/// that one; a small sphere behind the gap (hidden behind them at every other pixel it reaches),
/// and `fillers` spheres behind it all, all at random ids.
struct GapScene {
    CullCase cs;
    int small_id = -1;
    std::vector<int> big_ids;
};

/// The distance from the eye (orthographic: the view plane) of the big spheres' centres.
double gap_near(const CullView& v) { return v.pinhole() ? 150 : 50 * v.vp.pixel_size; }

GapScene gap_scene(Rng& rng, const CullView& v, int gr, int gc, int fillers) {
    const double a = 30;  // the big spheres are centred on the rays of (gr ± a, gc ± a)
    const double near = gap_near(v), far = 1.4 * near, small_r = 3 * footprint(v, far);
    const lanecast::Ray<double> gap = view_ray(v, gr, gc);
    // (object, role): −1 filler, 0 the small sphere, 1 a big one; inserted at random places.
    std::vector<std::pair<ObjectDesc, int>> placed;
    for (int i = 0; i < fillers; ++i) {  // wholly behind the small sphere's front, along every ray
        const lanecast::Ray<double> ray = view_ray(v, rng.uniform(-2, v.vp.vres + 1), rng.uniform(-2, v.vp.hres + 1));
        const double t = rng.uniform(far + small_r, 3 * near), r = footprint(v, t) * rng.log_uniform(0.2, 6);
        placed.emplace_back(sphere(point_at(ray, t + r), r), -1);
    }
    auto place = [&](const ObjectDesc& o, int role) { placed.insert(placed.begin() + rng.below(int(placed.size()) + 1), {o, role}); };
    place(sphere(point_at(gap, far), small_r), 0);
    for (const int sr : {-1, 1})
        for (const int sc : {-1, 1}) {
            const Vec3 c = point_at(view_ray(v, gr + sr * a, gc + sc * a), near);
            // Halfway between the gap's ray and the farther of its two neighbours on this side
            // (about 0.35 pixels clear of each).
            const double in = std::max(distance_to_line(c, view_ray(v, gr + sr, gc)), distance_to_line(c, view_ray(v, gr, gc + sc)));
            place(sphere(c, 0.5 * (distance_to_line(c, gap) + in)), 1);
        }
    GapScene g;
    g.cs.name = "one-pixel gap at (row " + std::to_string(gr) + ", column " + std::to_string(gc) + "), " +
                std::to_string(fillers) + " spheres behind";
    g.cs.view = v;
    for (const auto& [o, role] : placed) {
        if (role == 0) g.small_id = int(g.cs.objects.size());
        if (role == 1) g.big_ids.push_back(int(g.cs.objects.size()));
        g.cs.objects.push_back(o);
    }
    return g;
}

TEST(RenderCullGap, SmallSphereSeenThroughAOnePixelGap) {
    const CullView views[] = {
        ortho_view(48, 40, 1, 100),
        pinhole_view(48, 40, 1, {{0, 0, 200}, {0, 0, 0}, {0, 1, 0}, 200, 1}),
        pinhole_view(48, 40, 1, {{10, -20, 30}, {40, 10, -100}, {0.2, 1, 0.1}, 60, 1.5}),  // oblique, the up vector off the axes
    };
    Rng rng(test_seed() + 17);
    Tally tally;
    int k = 0;
    for (CullView v : views) {
        const lanecast::ViewPlane full = v.vp;
        v.vp = sanitized_view(full);
        if (v.pinhole()) v.camera.pinhole.distance *= v.vp.pixel_size / full.pixel_size;  // the same angles per pixel
        const int H = v.vp.hres, V = v.vp.vres;
        // The view's middle, the first and last pixels, and both sides of tile edges (8 or 16).
        const int spots[][2] = {{V / 2, H / 2}, {15, 7}, {16, 8}, {0, 0}, {7, 31}, {8, 32}, {V - 1, H - 1}, {15, 8}, {31, 23}, {0, 16}};
        for (int n = 0; n < sanitized_count(v.pinhole() ? 5 : int(std::size(spots)), 3); ++n) {
            const int gr = spots[n][0], gc = spots[n][1];
            if (gr >= V || gc >= H) continue;
            const GapScene g = gap_scene(rng, v, gr, gc, sanitized_count(600));
            const std::string where = "seed " + std::to_string(test_seed()) + " gap case " + std::to_string(k++);
            // The construction: every pixel but the gap inside a big sphere's silhouette, by 0.05
            // pixels or more, the gap outside all four.
            const double fp = footprint(v, gap_near(v));
            long uncovered = 0;
            for (int r = 0; r < V; ++r)
                for (int c = 0; c < H; ++c) {
                    double clear = std::numeric_limits<double>::infinity();
                    for (const int id : g.big_ids) {
                        const lanecast::SphereDesc& s = g.cs.objects[std::size_t(id)].sphere;
                        clear = std::min(clear, distance_to_line(s.center, exact_ray(v, r, c)) - s.radius);
                    }
                    const bool is_gap = r == gr && c == gc;
                    if (is_gap ? clear < 0.05 * fp : clear > -0.05 * fp) ++uncovered;
                }
            ASSERT_EQ(uncovered, 0) << where << ": the big spheres must cover every pixel but the gap";
            ASSERT_EQ(g.big_ids.size(), 4u);
            PathRun run;
            run.threads = kThreads[std::size_t(k) % kThreadCounts], run.reference_isa = std::size_t(k);
            compare_paths(g.cs, run, where, tally, [&](const PathFrames& f, const std::string& what) {
                for (const Frame* frame : {&f.culled, &f.binned, &f.unbinned}) {
                    const char* path = frame == &f.culled ? "culled" : frame == &f.binned ? "binned" : "unbinned";
                    if (frame->id.size() != std::size_t(H) * std::size_t(V)) continue;
                    EXPECT_EQ(frame->id[pixel_index(v, gr, gc)], g.small_id) << what << ": " << path << ": the gap pixel";
                    long wrong = 0;
                    for (std::size_t i = 0; i < frame->id.size(); ++i) {
                        if (i == pixel_index(v, gr, gc)) continue;
                        wrong += std::find(g.big_ids.begin(), g.big_ids.end(), frame->id[i]) == g.big_ids.end();
                    }
                    EXPECT_EQ(wrong, 0) << what << ": " << path << ": pixels other than the gap not showing a big sphere";
                }
            });
        }
    }
    print_tally("one-pixel gaps", tally);
}

// ---------------------------------------------------------------------------------------------
// Every sphere owns a pixel

enum class Backdrop { none, sphere_behind, enclosing, plane };

const char* backdrop_name(Backdrop b) {
    switch (b) {
        case Backdrop::none: return "no backdrop";
        case Backdrop::sphere_behind: return "a large sphere behind";
        case Backdrop::enclosing: return "a sphere enclosing the eye";
        case Backdrop::plane: return "a plane behind";
    }
    return "?";
}

/// A small sphere on the ray of every third pixel of every third row, at a distance scattered
/// by a fixed LCG and of radius 0.3–1 pixels there: each is the only sphere at its own pixel,
/// and nothing hides it. The backdrop, behind them all, fills the view, so that every tile has a
/// finite depth bound that every grid sphere lies in front of.
struct GridScene {
    CullCase cs;
    std::vector<std::pair<std::size_t, int>> owners;  ///< (pixel, id)
};

GridScene grid_scene(const CullView& v, Backdrop backdrop) {
    GridScene g;
    g.cs.view = v;
    g.cs.name = std::string("grid, ") + backdrop_name(backdrop);
    std::uint64_t state = 987654321;
    auto next = [&] {  // Knuth's MMIX LCG, in [0, 1)
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return double(state >> 11) * 0x1p-53;
    };
    const double t_lo = v.pinhole() ? 100 : 40, t_hi = v.pinhole() ? 400 : 200;
    for (int r = 1; r < v.vp.vres; r += 3)
        for (int c = 1; c < v.vp.hres; c += 3) {
            const lanecast::Ray<double> ray = exact_ray(v, r, c);
            const double t = t_lo + (t_hi - t_lo) * next();
            const double radius = footprint(v, t) * (0.3 + 0.7 * next());
            g.owners.emplace_back(pixel_index(v, r, c), int(g.cs.objects.size()));
            g.cs.objects.push_back(sphere(point_at(ray, t + radius), radius));
        }
    const Vec3 centre = origin_of(view_ray(v, 0.5 * v.vp.vres - 0.5, 0.5 * v.vp.hres - 0.5));
    const Vec3 ahead = direction_of(view_ray(v, 0.5 * v.vp.vres - 0.5, 0.5 * v.vp.hres - 0.5));
    ObjectDesc back;
    switch (backdrop) {
        case Backdrop::none: return g;
        case Backdrop::sphere_behind: back = sphere(axpy(centre, 10 * t_hi, ahead), 8 * t_hi); break;
        case Backdrop::enclosing: back = sphere(axpy(centre, 0.1 * t_hi, {0.3, -0.2, 0.1}), 5 * t_hi); break;
        case Backdrop::plane: back = plane(axpy(centre, 2 * t_hi, ahead), axpy(scaled(ahead, -1), 0.1, {0.3, -0.5, 0.2})); break;
    }
    const std::size_t at = g.cs.objects.size() / 2;  // a middle id: half the grid's ids below it
    g.cs.objects.insert(g.cs.objects.begin() + std::ptrdiff_t(at), back);
    for (auto& [pixel, id] : g.owners) id += std::size_t(id) >= at ? 1 : 0;
    return g;
}

TEST(RenderCullGrid, EverySphereOwnsAPixel) {
    const CullView views[] = {
        ortho_view(96, 72, 1, 100),
        pinhole_view(96, 72, 1, {{0, 5, 300}, {0, 0, 0}, {0, 1, 0}, 120, 1}),
    };
    Tally tally;
    int k = 0;
    for (CullView v : views) {
        const lanecast::ViewPlane full = v.vp;
        v.vp = sanitized_view(full);
        if (v.pinhole()) v.camera.pinhole.distance *= v.vp.pixel_size / full.pixel_size;
        for (const Backdrop backdrop : {Backdrop::none, Backdrop::sphere_behind, Backdrop::enclosing, Backdrop::plane}) {
            const GridScene g = grid_scene(v, backdrop);
            const std::string where = "grid case " + std::to_string(k++);
            PathRun run;
            run.threads = kThreads[std::size_t(k) % kThreadCounts], run.reference_isa = std::size_t(k);
            compare_paths(g.cs, run, where, tally, [&](const PathFrames& f, const std::string& what) {
                for (const Frame* frame : {&f.culled, &f.binned, &f.unbinned}) {
                    const char* path = frame == &f.culled ? "culled" : frame == &f.binned ? "binned" : "unbinned";
                    if (frame->id.size() != std::size_t(v.vp.hres) * std::size_t(v.vp.vres)) continue;
                    long hidden = 0;
                    for (const auto& [pixel, id] : g.owners)
                        if (frame->id[pixel] != id && ++hidden <= 3)
                            ADD_FAILURE() << what << ": " << path << ": sphere " << id << " not seen at its pixel (row "
                                          << pixel / std::size_t(v.vp.hres) << ", column " << pixel % std::size_t(v.vp.hres)
                                          << "), which shows " << frame->id[pixel];
                    EXPECT_EQ(hidden, 0) << what << ": " << path << ": grid spheres not seen at their pixels";
                    if (backdrop != Backdrop::none) {
                        EXPECT_EQ(hits_in(*frame), long(frame->id.size())) << what << ": " << path << ": the backdrop fills the view";
                    }
                }
            });
        }
    }
    print_tally("grids", tally);
}

// ---------------------------------------------------------------------------------------------
// The margins of the box projection and of the leaf test

// Double rays from a view plane or an eye far from the origin whose coordinates are not floats.
// The box projection works in float from zw or the eye rounded to float, here 0.06 off. The pad
// of the projected boxes, 16 u_float of the coordinates' reach, must cover that:
// - orthographically, the near bound of every box would lie 0.06 too far, beyond the lead of
//   spheres on a backdrop plane (zw = 2^20 + 0.0626 rounds to 2^20 + 0.125);
// - through the pinhole (looking along +y, u = +x; the eye's x 2^20 + 0.5 ± 0.06), every box
//   would lie 30 pixels off sideways. One sphere per case, of radius 10 or 25 pixels, whose box,
//   rounded outward to float, reaches at most 21 pixels beyond it on the side the box would move
//   away from: a tile of the sphere or more would be lost.
TEST(RenderCullMargins, ViewsFarFromTheOrigin) {
    Tally tally;
    int k = 0;
    auto run_case = [&](const CullCase& cs, long spheres) {
        const std::string where = "far case " + std::to_string(k++);
        for (const Precision p : {Precision::f32, Precision::f64}) {
            PathRun run;
            run.precisions = {p}, run.formulations = {Quadratic::stable}, run.threads = kThreads[std::size_t(k) % kThreadCounts];
            run.reference_isa = std::size_t(k);
            compare_paths(cs, run, where, tally, [&](const PathFrames& fr, const std::string& what) {
                if (p == Precision::f32) return;
                std::set<std::int32_t> seen(fr.unbinned.id.begin(), fr.unbinned.id.end());
                seen.erase(-1), seen.erase(0);  // the backdrop
                EXPECT_EQ(long(seen.size()), spheres) << what << ": every sphere must show in the reference";
            });
        }
    };
    {  // orthographic: spheres on every third pixel of every third row, 0.3 pixels across, their
       // fronts 0.01–0.05 before the backdrop
        CullCase cs;
        cs.view = ortho_view(40, 32, 0.01, 1048576.0626);
        cs.view.vp = sanitized_view(cs.view.vp);
        cs.name = "view plane far from the origin, spheres just before a backdrop";
        const CullView& v = cs.view;
        std::uint64_t state = 1234567;
        auto next = [&] {  // Knuth's MMIX LCG, in [0, 1)
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            return double(state >> 11) * 0x1p-53;
        };
        cs.objects.push_back(plane({0, 0, 0}, {0, 0, 1}));
        for (int r = 1; r < v.vp.vres; r += 3)
            for (int c = 1; c < v.vp.hres; c += 3) {
                const lanecast::Ray<double> ray = exact_ray(v, r, c);
                const double t = v.vp.zw - 0.05 * (0.2 + 0.8 * next()), radius = 0.15 * v.vp.pixel_size;
                cs.objects.push_back(sphere(point_at(ray, t + radius), radius));
            }
        run_case(cs, long(cs.objects.size()) - 1);
    }
    const double f = 1048576.5, half = 0.0625;  // a float, and half the floats' spacing there
    for (const double side : {1.0, -1.0})
        for (const double radius : {0.02, 0.05}) {
            // The eye 0.06 from f (its float), towards the sphere, whose centre lies just beyond
            // f ± half, so that in float it rounds away from f, and its box ends at f.
            const Vec3 eye{f + 0.06 * side, 0.3, -0.2};
            CullCase cs;
            cs.view = pinhole_view(48, 32, 1, {eye, axpy(eye, 2, {0, 1, 0}), {0, 0, 1}, 1000, 1});
            const lanecast::ViewPlane full = cs.view.vp;
            cs.view.vp = sanitized_view(full);
            cs.view.camera.pinhole.distance *= cs.view.vp.pixel_size / full.pixel_size;
            cs.name = "eye far from the origin, a sphere of radius " + std::to_string(radius) + " at " +
                      (side > 0 ? "+" : "-") + "x";
            cs.objects = {plane(axpy(eye, 4, {0, 1, 0}), {0, -1, 0}),
                          sphere({f + side * (half + 1e-9), eye.y + 2, eye.z + 0.01}, radius)};
            run_case(cs, 1);
        }
    print_tally("far from the origin", tally);
}

// A large disk grazing the origins of a vector's edge column or row from outside, near the
// view's centre (|x| ≪ r): its offset from the edge is below the spacing of T values near r, so
// the solve's x − cx rounds onto the disk and accepts the ray, while the centre lies beyond the
// edge by more than r: the leaf test's reach must exceed r by its rounding margin.
template <class T>
void disk_grazing(Tally& tally) {
    constexpr Precision p = precision_of<T>();
    const CullView v = ortho_view(16, 16, 0.3, 100);
    int k = 0, beyond = 0;  // beyond: edge pixels shown though the centre lies more than r beyond the edge
    for (const double radius : {97.0, 101.3, 150.7, 203.7, 250.1, 333.3}) {
        const T r = T(radius);
        for (int side = 0; side < 4; ++side)
            for (int j = -2; j <= 3; ++j) {
                // side 0: right of column 7 (the first tile's last); 1: left of column 8; 2, 3: rows.
                const bool across = side < 2;
                const int edge = side % 2 == 0 ? 7 : 8;
                const lanecast::Ray<T> ray = pixel_ray<T>(v.vp, across ? 8 : edge, across ? edge : 8);
                const T at = across ? ray.ox : ray.oy, other = across ? ray.oy : ray.ox;
                const double sign = side % 2 == 0 ? 1 : -1;
                T centre = T((long double)(at) + sign * (long double)(r));  // then j T values farther out
                const T outward = sign * j > 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
                for (int step = 0; step < std::abs(j); ++step) centre = std::nextafter(centre, outward);
                CullCase cs;
                cs.view = v;
                cs.name = "disk of radius " + std::to_string(radius) + " grazing " + (across ? "column " : "row ") +
                          std::to_string(edge) + (sign > 0 ? " from above" : " from below") + ", " +
                          std::to_string(j) + " values out";
                const Vec3 c = across ? Vec3{double(centre), double(other), 50} : Vec3{double(other), double(centre), 50};
                cs.objects = {sphere(c, double(r))};
                // Exact in long double: the centre's offset from the edge, less r.
                const long double out = sign * ((long double)(centre) - (long double)(at)) - (long double)(r);
                const std::size_t pixel = across ? pixel_index(v, 8, edge) : pixel_index(v, edge, 8);
                PathRun run;
                run.precisions = {p}, run.formulations = {Quadratic::stable}, run.reference_isa = std::size_t(k++);
                compare_paths(cs, run, "disk case " + std::to_string(k), tally, [&](const PathFrames& f, const std::string&) {
                    if (f.unbinned.id.size() > pixel) beyond += out > 0 && f.unbinned.id[pixel] == 0;
                });
            }
    }
    EXPECT_GT(beyond, 0) << precision_name<T>() << ": no edge pixel shows a disk whose centre lies more than r beyond it";
}

TEST(RenderCullMargins, LargeDisksGrazingAVectorsEdgeColumnOrRow) {
    Tally tally;
    disk_grazing<float>(tally);
    disk_grazing<double>(tally);
    print_tally("disks grazing vector edges", tally);
}

// A huge sphere seen from just outside its surface (within a few float ulps of its radius),
// tangent to the plane through a vector's right edge column (the first tile's last) from the
// right. In float that column's rays run past it at distances the solve gets wrong by about u·r,
// far more than half a pixel at the tangent point (~1 from the eye): some are hit though the
// whole sphere lies beyond their plane. The leaf test's reach must cover the solve's error, not
// just the frustum planes' half pixel.
TEST(RenderCullMargins, HugeSphereGrazingAVectorsEdgeFromNearItsSurface) {
    const Vec3 eye{0.3, -0.2, 0.1};
    const double pixel = 1.25 * 0x1p-15;  // radians per pixel: a half pixel just over culls()' 2^-16
    const CullView v = pinhole_view(16, 8, pixel, {eye, axpy(eye, 1, normalized({0.2, 0.3, -1})), {0, 1, 0}, 1, 1});
    const Basis b = basis_of(v.camera.pinhole);
    const Vec3 d = direction_of(exact_ray(v, 3, 7));
    Vec3 n = normalized(cross(b.v, d));  // the normal of the plane through column 7's rays, to the right
    if (dot(n, b.u) < 0) n = scaled(n, -1);
    Tally tally;
    int k = 0, outside = 0;  // outside: column 7's pixels shown in float with the sphere beyond their plane
    for (const double radius : {1024.0, 3000.0})
        for (const double tangent : {0.7, 1.4})  // the tangent point's distance from the eye
            for (int j = -4; j <= 16; ++j) {
                const double gap = 0.25 * j * 0x1p-24 * radius;  // beyond the tangent, in quarters of u_float·r
                CullCase cs;
                cs.view = v;
                cs.name = "sphere of radius " + std::to_string(radius) + " tangent at " + std::to_string(tangent) +
                          " from the eye to column 7's plane, " + std::to_string(j) + "/4 u·r beyond it";
                cs.objects = {sphere(axpy(axpy(eye, tangent, d), radius + gap, n), radius)};
                // The sphere as the float scene holds it, beyond column 7's plane by more than its radius.
                const lanecast::SphereDesc& s = cs.objects[0].sphere;
                const Vec3 cf{double(float(s.center.x)), double(float(s.center.y)), double(float(s.center.z))};
                const bool beyond = dot(minus(cf, eye), n) > double(float(radius)) * (1 + 1e-12);
                for (const Precision p : {Precision::f32, Precision::f64}) {
                    PathRun run;
                    run.precisions = {p}, run.formulations = {Quadratic::stable}, run.reference_isa = std::size_t(k++);
                    compare_paths(cs, run, "grazing case " + std::to_string(k), tally, [&](const PathFrames& f, const std::string&) {
                        if (p != Precision::f32 || !beyond || f.unbinned.id.size() != 16 * 8) return;
                        for (int r = 0; r < 8; ++r) outside += f.unbinned.id[pixel_index(v, r, 7)] == 0;
                    });
                }
            }
    EXPECT_GT(outside, 0) << "no pixel of column 7 shows the sphere from beyond its plane in float";
    print_tally("huge spheres grazing vector edges", tally);
}

}  // namespace cull
}  // namespace lctest
