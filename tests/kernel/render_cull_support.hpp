#pragma once
// The culled render path against the two it must equal. A scene built with Accel::bvh and
// rendered with binning on walks its BVH front to back per screen region, culling by a depth
// bound per tile (docs/design.md §10, §12, §13); Accel::none with binning on is the per-view
// binning; binning off is the unbinned reference, every sphere for every pixel. All three give
// the same id and the same t bits at every pixel: for both cameras, float and double, both
// formulations (textbook scenes take other paths, with the same bits), every ISA this CPU runs
// and 1, 2, 3, 5 or 7 threads.
//
// What the suites share (render_cull_random_test.cpp, render_cull_cases_test.cpp,
// render_cull_ties_test.cpp): views of either camera and their labels, pixel rays in double (and
// as the renderer casts them in T), step_ulps, and compare_paths, which renders a case through
// all three paths and counts the pixels where the first two differ from the reference.
#include "render_support.hpp"
#include "rng.hpp"
#include "sanitized.hpp"
#include "test_config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace lctest {
namespace cull {  // named, not anonymous: kernel_render_test is a unity build

using lanecast::Frame;
using lanecast::Precision;
using lanecast::Quadratic;
using lanecast::Vec3;

constexpr int kThreads[] = {1, 2, 3, 5, 7};
constexpr std::size_t kThreadCounts = std::size(kThreads);

inline const char* precision_label(Precision p) { return p == Precision::f32 ? "float" : "double"; }

/// Positive x moved j representable T values up (j < 0: down, to the least positive at most).
template <class T>
T step_ulps(T x, long j) {
    using I = std::conditional_t<sizeof(T) == sizeof(float), std::int32_t, std::int64_t>;
    return std::bit_cast<T>(std::max<I>(std::bit_cast<I>(x) + I(j), 1));
}

// ---------------------------------------------------------------------------------------------
// Views

/// A view plane and the camera it is seen through.
struct CullView {
    lanecast::ViewPlane vp;
    lanecast::Camera camera;
    [[nodiscard]] bool pinhole() const { return camera.projection == lanecast::Projection::pinhole; }
};

inline CullView ortho_view(int hres, int vres, double s, double zw) {
    CullView v;
    v.vp.hres = hres, v.vp.vres = vres, v.vp.pixel_size = s, v.vp.zw = zw;
    return v;
}

inline CullView pinhole_view(int hres, int vres, double s, const lanecast::PinholeCamera& cam) {
    CullView v;
    v.vp.hres = hres, v.vp.vres = vres, v.vp.pixel_size = s;
    v.camera = {lanecast::Projection::pinhole, cam};
    return v;
}

inline std::string str(const Vec3& v) {
    std::ostringstream o;
    o.precision(17);
    o << '(' << v.x << ',' << v.y << ',' << v.z << ')';
    return o.str();
}

/// Everything needed to replay the view: "37x29 s=0.5 orthographic zw=3" or "... pinhole eye=...".
inline std::string view_label(const CullView& v) {
    std::ostringstream o;
    o.precision(17);
    o << v.vp.hres << 'x' << v.vp.vres << " s=" << v.vp.pixel_size;
    if (!v.pinhole()) {
        o << " orthographic zw=" << v.vp.zw;
    } else {
        const lanecast::PinholeCamera& c = v.camera.pinhole;
        o << " pinhole eye=" << str(c.eye) << " look_at=" << str(c.look_at) << " up=" << str(c.up)
          << " distance=" << c.distance << " zoom=" << c.zoom;
    }
    return o.str();
}

/// The pinhole basis of §13 in double.
struct Basis {
    Vec3 u, v, w;
};
inline Basis basis_of(const lanecast::PinholeCamera& c) {
    const Vec3 w = normalized(minus(c.eye, c.look_at));
    const Vec3 u = normalized(cross(c.up, w));
    return {u, cross(w, u), w};
}

/// The ray through view-plane position (row, col) in double with a unit direction, also between
/// pixels and beyond the image (to place objects around pixels). At a pixel of the image it is
/// the renderer's ray up to rounding; exact_ray is the renderer's own.
inline lanecast::Ray<double> view_ray(const CullView& v, double row, double col) {
    const lanecast::ViewPlane& vp = v.vp;
    const double x = col + 0.5 - 0.5 * vp.hres, y = row + 0.5 - 0.5 * vp.vres;
    if (!v.pinhole()) return {vp.pixel_size * x, vp.pixel_size * y, vp.zw, 0, 0, -1};
    const lanecast::PinholeCamera& c = v.camera.pinhole;
    const Basis b = basis_of(c);
    const double k = vp.pixel_size / c.zoom;
    const Vec3 d = normalized(axpy(axpy(scaled(b.u, k * x), k * y, b.v), -c.distance, b.w));
    return {c.eye.x, c.eye.y, c.eye.z, d.x, d.y, d.z};
}

/// Pixel (row, col)'s ray as the renderer casts it in T, widened to double.
template <class T>
lanecast::Ray<double> exact_ray_in(const CullView& v, int row, int col) {
    const lanecast::Ray<T> r = v.pinhole() ? lanecast::pinhole_ray<T>(v.camera.pinhole, v.vp, row, col) : pixel_ray<T>(v.vp, row, col);
    return {double(r.ox), double(r.oy), double(r.oz), double(r.dx), double(r.dy), double(r.dz)};
}
inline lanecast::Ray<double> exact_ray(const CullView& v, int row, int col) { return exact_ray_in<double>(v, row, col); }

inline Vec3 origin_of(const lanecast::Ray<double>& r) { return {r.ox, r.oy, r.oz}; }
inline Vec3 direction_of(const lanecast::Ray<double>& r) { return {r.dx, r.dy, r.dz}; }
inline Vec3 point_at(const lanecast::Ray<double>& r, double t) { return axpy(origin_of(r), t, direction_of(r)); }

/// Distance from p to the line of r (r's direction of unit length).
inline double distance_to_line(const Vec3& p, const lanecast::Ray<double>& r) {
    const Vec3 f = minus(p, origin_of(r)), d = direction_of(r);
    const Vec3 off = axpy(f, -dot(f, d), d);
    return std::sqrt(dot(off, off));
}

/// The distance between neighbouring pixels' rays at distance t (at the view's centre).
inline double footprint(const CullView& v, double t) {
    return v.pinhole() ? t * v.vp.pixel_size / (v.camera.pinhole.zoom * v.camera.pinhole.distance) : v.vp.pixel_size;
}

inline std::size_t pixel_index(const CullView& v, int row, int col) {
    return std::size_t(row) * std::size_t(v.vp.hres) + std::size_t(col);
}

// ---------------------------------------------------------------------------------------------
// The three paths

/// One scene seen through one view.
struct CullCase {
    std::string name;
    CullView view;
    std::vector<ObjectDesc> objects;
    double epsilon = 1e-6;
    lanecast::Precisions precisions = lanecast::Precisions::both;  ///< what the scenes are built for
};

inline Frame render_view(const lanecast::Scene& scene, const CullView& v, Precision p, bool binning, int threads,
                         lanecast::RenderStats* stats = nullptr) {
    lanecast::RenderOptions opt;
    opt.precision = p, opt.binning = binning, opt.threads = threads, opt.camera = v.camera, opt.stats = stats;
    return render_or_fail(scene, v.vp, opt);
}

/// What compare_paths renders.
struct PathRun {
    std::vector<Precision> precisions{Precision::f32, Precision::f64};  ///< each one the case's scenes are built for
    std::vector<Quadratic> formulations{Quadratic::stable, Quadratic::textbook};
    int threads = 1;                ///< the culled render's on one ISA (the others: 1) in float, the next of kThreads
                                    ///< in double (binned and unbinned: 1; render_binning_threads_test and
                                    ///< pinhole_binning_threads_test vary theirs; OpenMP teams cost ~1 ms a render here)
    std::size_t reference_isa = 0;  ///< supported_isas()[this % size] renders the float reference, the next one the double
};

/// One config's frames: the culled path (Accel::bvh, binning), the per-view binning (Accel::none,
/// binning) and the unbinned reference.
struct PathFrames {
    Frame culled, binned, unbinned;
};

/// Totals over a test, printed at its end.
struct Tally {
    long renders = 0, pixels = 0, hits = 0, differing = 0;
    std::uint64_t nodes = 0;  ///< RenderStats::nodes_visited of the culled renders (0 until the culled path exists)
};

/// Renders `cs` in every precision and formulation of the run on every ISA through the culled and
/// the binned path, and once per precision and formulation unbinned (on one ISA, rotating with
/// run.reference_isa: every ISA gives the same bits, equivalence_isa_test), and counts the pixels
/// where either differs from the reference in id or t bits, failing with the first few of them
/// and `where`, the view, precision, ISA, formulation and threads. Then calls check(frames, what)
/// for every render, `what` naming it.
template <class Check>
void compare_paths(const CullCase& cs, const PathRun& run, const std::string& where, Tally& tally, Check&& check) {
    const std::vector<lanecast::Isa> isas = lanecast::supported_isas();
    const std::string head = where + " | " + cs.name + " | " + view_label(cs.view);
    for (const Quadratic q : run.formulations) {
        std::vector<lanecast::Scene> bvh, flat;  // per ISA
        for (const lanecast::Isa isa : isas) {
            auto with = builder_for(cs.objects, {isa, q}, cs.epsilon).accel(lanecast::Accel::bvh).build(cs.precisions);
            auto without = builder_for(cs.objects, {isa, q}, cs.epsilon).accel(lanecast::Accel::none).build(cs.precisions);
            ASSERT_TRUE(with.has_value() && without.has_value()) << head << ": " << with.error() << without.error();
            if (with->sphere_count() > 0) {
                ASSERT_EQ(with->accel(), lanecast::Accel::bvh) << head << ": " << with->describe();
            }
            ASSERT_EQ(without->accel(), lanecast::Accel::none) << head;
            bvh.push_back(*with), flat.push_back(*without);
        }
        for (std::size_t pi = 0; pi < run.precisions.size(); ++pi) {
            const Precision p = run.precisions[pi];
            const std::size_t ref = (run.reference_isa + pi) % isas.size();
            const int threads = kThreads[std::size_t(std::find(kThreads, kThreads + kThreadCounts, run.threads) - kThreads + std::ptrdiff_t(pi)) % kThreadCounts];
            const Frame unbinned = render_view(flat[ref], cs.view, p, false, 1);
            ASSERT_EQ(unbinned.id.size(), std::size_t(cs.view.vp.hres) * std::size_t(cs.view.vp.vres)) << head;
            tally.renders += 1, tally.pixels += long(unbinned.id.size()), tally.hits += hits_in(unbinned);
            for (std::size_t i = 0; i < isas.size(); ++i) {
                const int culled_threads = i == (ref + 1) % isas.size() ? threads : 1;
                const std::string what = head + " | " + precision_label(p) + " " + describe(Config{isas[i], q}) + " | culled on " +
                                         std::to_string(culled_threads) + " threads (binned, unbinned: 1; unbinned on " +
                                         lanecast::to_string(isas[ref]) + ")";
                lanecast::RenderStats stats;
                PathFrames f{render_view(bvh[i], cs.view, p, true, culled_threads, &stats), render_view(flat[i], cs.view, p, true, 1),
                             unbinned};
                const long culled = count_differences(f.culled, unbinned, what + ": culled vs unbinned");
                const long binned = count_differences(f.binned, unbinned, what + ": binned vs unbinned");
                EXPECT_EQ(culled, 0) << "pixels where the culled path differs: " << what;
                EXPECT_EQ(binned, 0) << "pixels where the per-view binning differs: " << what;
                tally.renders += 2, tally.differing += culled + binned, tally.nodes += stats.nodes_visited;
                check(f, what);
            }
        }
    }
}

inline void print_tally(const char* test, const Tally& t) {
    std::printf("[cull] %s: %ld renders, %ld reference pixels (%.1f %% hit), %ld differing, culled renders visited %llu BVH "
                "nodes\n",
                test, t.renders, t.pixels, t.pixels > 0 ? 100.0 * double(t.hits) / double(t.pixels) : 0.0, t.differing,
                static_cast<unsigned long long>(t.nodes));
}

}  // namespace cull
}  // namespace lctest
