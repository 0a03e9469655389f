// The culled render path against the two it must equal. A scene built with Accel::bvh and
// rendered with binning on walks its BVH front to back per screen region, culling by a depth
// bound per tile (docs/design.md §10, §12, §13); Accel::none with binning on is the per-view
// binning; binning off is the unbinned reference, every sphere for every pixel. All three give
// the same id and the same t bits at every pixel: for both cameras, float and double, both
// formulations (textbook scenes take other paths, with the same bits), every ISA this CPU runs
// and 1, 2, 3 or 5 threads.
// - Randomized views of random scenes (seeded: LANECAST_TEST_SEED; the seed, case, view,
//   precision, ISA and threads are printed with the first differing pixels): the eye outside a
//   cloud, inside it, inside a sphere; spheres straddling the eye's plane and behind it; nested
//   and duplicated spheres (the lower id wins); radii over six decades; spheres grazing pixels'
//   rays by a few ulps (where the margins of the binning and of the culled walk decide); planes;
//   nothing hit. And one scene through a sequence of views (nothing carried between renders).
// - Named cases with exact expectations: a sphere seen only through a one-pixel gap between
//   large spheres in front of it; a grid where every sphere owns a pixel in front of a backdrop;
//   and depth near-ties at a tile's depth bound (a carpet of spheres at one depth, with
//   contenders a few ulps nearer or farther, or exactly tied, in both id orders), where the
//   expected frame is combined from renders of groups of objects that cannot interact.
#include "render_support.hpp"
#include "rng.hpp"
#include "sanitized.hpp"
#include "test_config.hpp"
#include "ulp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <set>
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

constexpr int kThreads[] = {1, 2, 3, 5};

const char* precision_label(Precision p) { return p == Precision::f32 ? "float" : "double"; }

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

CullView ortho_view(int hres, int vres, double s, double zw) {
    CullView v;
    v.vp.hres = hres, v.vp.vres = vres, v.vp.pixel_size = s, v.vp.zw = zw;
    return v;
}

CullView pinhole_view(int hres, int vres, double s, const lanecast::PinholeCamera& cam) {
    CullView v;
    v.vp.hres = hres, v.vp.vres = vres, v.vp.pixel_size = s;
    v.camera = {lanecast::Projection::pinhole, cam};
    return v;
}

std::string str(const Vec3& v) {
    std::ostringstream o;
    o.precision(17);
    o << '(' << v.x << ',' << v.y << ',' << v.z << ')';
    return o.str();
}

/// Everything needed to replay the view: "37x29 s=0.5 orthographic zw=3" or "... pinhole eye=...".
std::string view_label(const CullView& v) {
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
Basis basis_of(const lanecast::PinholeCamera& c) {
    const Vec3 w = normalized(minus(c.eye, c.look_at));
    const Vec3 u = normalized(cross(c.up, w));
    return {u, cross(w, u), w};
}

/// The ray through view-plane position (row, col) in double with a unit direction, also between
/// pixels and beyond the image (to place objects around pixels). At a pixel of the image it is
/// the renderer's ray up to rounding; exact_ray is the renderer's own.
lanecast::Ray<double> view_ray(const CullView& v, double row, double col) {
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
lanecast::Ray<double> exact_ray(const CullView& v, int row, int col) { return exact_ray_in<double>(v, row, col); }

Vec3 origin_of(const lanecast::Ray<double>& r) { return {r.ox, r.oy, r.oz}; }
Vec3 direction_of(const lanecast::Ray<double>& r) { return {r.dx, r.dy, r.dz}; }
Vec3 point_at(const lanecast::Ray<double>& r, double t) { return axpy(origin_of(r), t, direction_of(r)); }

/// Distance from p to the line of r (r's direction of unit length).
double distance_to_line(const Vec3& p, const lanecast::Ray<double>& r) {
    const Vec3 f = minus(p, origin_of(r)), d = direction_of(r);
    const Vec3 off = axpy(f, -dot(f, d), d);
    return std::sqrt(dot(off, off));
}

/// The distance between neighbouring pixels' rays at distance t (at the view's centre).
double footprint(const CullView& v, double t) {
    return v.pinhole() ? t * v.vp.pixel_size / (v.camera.pinhole.zoom * v.camera.pinhole.distance) : v.vp.pixel_size;
}

std::size_t pixel_index(const CullView& v, int row, int col) { return std::size_t(row) * std::size_t(v.vp.hres) + std::size_t(col); }

// ---------------------------------------------------------------------------------------------
// The three paths

/// One scene seen through one view.
struct CullCase {
    std::string name;
    CullView view;
    std::vector<ObjectDesc> objects;
    double epsilon = 1e-6;
};

Frame render_view(const lanecast::Scene& scene, const CullView& v, Precision p, bool binning, int threads,
                  lanecast::RenderStats* stats = nullptr) {
    lanecast::RenderOptions opt;
    opt.precision = p, opt.binning = binning, opt.threads = threads, opt.camera = v.camera, opt.stats = stats;
    return render_or_fail(scene, v.vp, opt);
}

/// What compare_paths renders.
struct PathRun {
    std::vector<Precision> precisions{Precision::f32, Precision::f64};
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
            auto with = builder_for(cs.objects, {isa, q}, cs.epsilon).accel(lanecast::Accel::bvh).build();
            auto without = builder_for(cs.objects, {isa, q}, cs.epsilon).accel(lanecast::Accel::none).build();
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
            const int threads = kThreads[std::size_t(std::find(kThreads, kThreads + 4, run.threads) - kThreads + std::ptrdiff_t(pi)) % 4];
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

void print_tally(const char* test, const Tally& t) {
    std::printf("[cull] %s: %ld renders, %ld reference pixels (%.1f %% hit), %ld differing, culled renders visited %llu BVH "
                "nodes\n",
                test, t.renders, t.pixels, t.pixels > 0 ? 100.0 * double(t.hits) / double(t.pixels) : 0.0, t.differing,
                static_cast<unsigned long long>(t.nodes));
}

// ---------------------------------------------------------------------------------------------
// Random views

enum class Kind { outside, inside, in_sphere, crossing, nested, decades, grazing, nothing };
constexpr int kKinds = 8;

const char* kind_name(Kind k) {
    switch (k) {
        case Kind::outside: return "eye outside the cloud";
        case Kind::inside: return "eye inside the cloud";
        case Kind::in_sphere: return "eye inside a sphere";
        case Kind::crossing: return "spheres across the eye's plane and behind it";
        case Kind::nested: return "nested and duplicated spheres";
        case Kind::decades: return "radii over six decades";
        case Kind::grazing: return "spheres grazing pixels' rays";
        case Kind::nothing: return "nothing in view";
    }
    return "?";
}

/// A view size: 1×1, 13×7, 37×29, one orthographic tile, a column past a tile, or random from 8×6
/// to 128×96, shrunk until the unbinned reference tests at most 4·10^6 sphere–pixel pairs.
std::pair<int, int> random_size(Rng& rng, int spheres) {
    static constexpr int kFixed[][2] = {{1, 1}, {13, 7}, {37, 29}, {8, 16}, {9, 33}};
    const int pick = rng.below(10);
    if (pick < 5) return {kFixed[pick][0], kFixed[pick][1]};
    int hres = 8 + rng.below(121), vres = 6 + rng.below(91);
    while (double(hres) * vres * spheres > 4e6) hres = std::max(1, hres * 4 / 5), vres = std::max(1, vres * 4 / 5);
    return {hres, vres};
}

/// A radius for a cloud of mean spacing `spacing`: 0.05–1.5 spacings, or 10^−3–10^3 for `decades`.
double random_radius(Rng& rng, Kind kind, double spacing) {
    return kind == Kind::decades ? spacing * std::pow(10.0, rng.uniform(-3, 3)) : spacing * rng.log_uniform(0.05, 1.5);
}

/// Inserts o at a random place (a random id; the ids after it move up).
void insert_randomly(Rng& rng, std::vector<ObjectDesc>& objects, const ObjectDesc& o) {
    objects.insert(objects.begin() + rng.below(int(objects.size()) + 1), o);
}

/// For `picks` random spheres: exact duplicates (one sphere sometimes 20 times, more than a leaf
/// holds), spheres nested in it (concentric and slightly smaller, or off-centre) and one around
/// it, each at a random id.
void add_nested_and_duplicates(Rng& rng, std::vector<ObjectDesc>& objects, int picks) {
    for (int i = 0; i < picks && !objects.empty(); ++i) {
        const ObjectDesc o = objects[std::size_t(rng.below(int(objects.size())))];
        if (!o.is_sphere) continue;
        const Vec3 c = o.sphere.center;
        const double r = o.sphere.radius;
        switch (rng.below(4)) {
            case 0: {
                const int copies = rng.chance(0.2) ? 20 : 1 + rng.below(3);
                for (int k = 0; k < copies; ++k) insert_randomly(rng, objects, o);
                break;
            }
            case 1:
                for (const double f : {0.5, 0.999, 1 - 1e-7}) insert_randomly(rng, objects, sphere(c, r * f));
                break;
            case 2: insert_randomly(rng, objects, sphere(axpy(c, 0.3 * r, rng.unit_vector()), 0.5 * r)); break;
            default: insert_randomly(rng, objects, sphere(c, 1.5 * r)); break;
        }
    }
}

/// Planes (some scenes) and a large epsilon (a few), both at random.
void add_planes_and_epsilon(Rng& rng, CullCase& cs, const Vec3& cc, double h) {
    if (rng.chance(0.3))
        for (int i = 0, n = 1 + rng.below(2); i < n; ++i) {
            const Vec3 n3 = rng.unit_vector();
            insert_randomly(rng, cs.objects, plane(axpy(cc, h, rng.in_cube(1)), n3));
        }
    if (rng.chance(0.12)) cs.epsilon = h * rng.log_uniform(0.01, 0.3);
}

/// m spheres grazing pixels' rays: each centred off a random pixel's ray (as the renderer casts
/// it in float or in double, at random), where the ray touches the side of the bounding
/// rectangle of its disk or of its projection, or any way across the ray, its
/// centre rounded to that precision, and its radius that precision's value nearest the centre's
/// distance from the ray, moved a few values up or down, or up to 2^24. The rounded solve hits or
/// misses there, and only the margins of the binning and of the culled walk keep every sphere it
/// hits.
/// Distances along the rays from (0, 2h].
void add_grazing(Rng& rng, CullCase& cs, int m, double h) {
    const CullView& v = cs.view;
    const Basis b = v.pinhole() ? basis_of(v.camera.pinhole) : Basis{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int i = 0; i < m; ++i) {
        const bool f32 = rng.chance(0.5);
        const int row = rng.below(v.vp.vres), col = rng.below(v.vp.hres);
        lanecast::Ray<double> ray = f32 ? exact_ray_in<float>(v, row, col) : exact_ray(v, row, col);
        const Vec3 d = normalized(direction_of(ray));
        ray.dx = d.x, ray.dy = d.y, ray.dz = d.z;
        const int axis = rng.below(5);
        const double angle = rng.uniform(0, 6.283185307179586);
        // Across the ray and, but for axis 4, square to the view's vertical (horizontal): the plane
        // through the ray and that axis touches the sphere, the side of its bounding rectangle.
        Vec3 across = axis == 4 ? axpy(scaled(b.u, std::cos(angle)), std::sin(angle), b.v)
                                : scaled(cross(d, axis < 2 ? b.v : b.u), axis % 2 ? -1 : 1);
        across = normalized(axpy(across, -dot(across, d), d));
        const double r = h * rng.log_uniform(1e-3, 0.5), t = r + 2 * h * rng.unit();
        Vec3 c = axpy(point_at(ray, t), r, across);
        if (f32) c = {double(float(c.x)), double(float(c.y)), double(float(c.z))};
        const double dist = distance_to_line(c, ray);
        // 0–3 values, or up to 2^24 (the solves place grazing hits up to ~u·|f| beyond the exact
        // sphere, textbook's up to ~u·|f|²/r: from a far small sphere, 10^6 of its radius's ulps).
        const int k = (rng.chance(0.5) ? rng.below(4) : int(std::exp2(rng.uniform(2, 24)))) * (rng.chance(0.5) ? 1 : -1);
        insert_randomly(rng, cs.objects, sphere(c, f32 ? double(step_ulps(float(dist), k)) : step_ulps(dist, k)));
    }
}

/// A random cloud of n spheres around cc of half-size h.
std::vector<ObjectDesc> random_cloud(Rng& rng, Kind kind, int n, const Vec3& cc, double h) {
    const double spacing = 2 * h / std::cbrt(double(n));
    std::vector<ObjectDesc> out;
    for (int i = 0; i < n; ++i) out.push_back(sphere(axpy(cc, h, rng.in_cube(1)), random_radius(rng, kind, spacing)));
    return out;
}

/// An orthographic view of a random scene of about n spheres of the given kind.
CullCase random_orthographic(Rng& rng, Kind kind, int n) {
    const auto [hres, vres] = random_size(rng, n);
    const double scale = std::pow(10.0, rng.uniform(-2, 3));
    const double h = scale * rng.log_uniform(0.3, 2);  // the cloud's half-size
    const double w = h * rng.log_uniform(0.4, 2.5);    // the window's half-size
    const Vec3 cc{rng.uniform(-0.7, 0.7) * w, rng.uniform(-0.7, 0.7) * w, scale * rng.uniform(-1, 1)};
    CullCase cs{"", ortho_view(hres, vres, 2 * w / std::max(hres, vres), 0), random_cloud(rng, kind, n, cc, h), 1e-6};
    double& zw = cs.view.vp.zw;
    zw = cc.z + h * (kind == Kind::outside ? rng.uniform(1.2, 3) : rng.uniform(-0.8, 0.8));
    switch (kind) {
        case Kind::in_sphere:  // spheres holding some of the view plane's origins
            for (int i = 0, m = 1 + rng.below(3); i < m; ++i) {
                const double r = h * rng.log_uniform(0.05, 1.5);
                const Vec3 c{rng.uniform(-w, w), rng.uniform(-w, w), zw + r * rng.uniform(-0.9, 0.9)};
                insert_randomly(rng, cs.objects, sphere(c, r));
                if (rng.chance(0.5)) insert_randomly(rng, cs.objects, sphere(c, 0.5 * r));
            }
            break;
        case Kind::crossing:
            for (int i = 0, m = 1 + n / 4; i < m; ++i) {
                const double r = random_radius(rng, kind, 2 * h / std::cbrt(double(n)));
                const double z = rng.chance(0.5) ? zw + r * rng.uniform(-1, 1) : zw + r + h * rng.uniform(0.01, 2);
                insert_randomly(rng, cs.objects, sphere({rng.uniform(-1.2 * w, 1.2 * w), rng.uniform(-1.2 * w, 1.2 * w), z}, r));
            }
            break;
        case Kind::nested: add_nested_and_duplicates(rng, cs.objects, 1 + n / 8); break;
        case Kind::nothing:
            if (rng.chance(0.5)) {  // every sphere behind the view plane
                double low = std::numeric_limits<double>::infinity();
                for (const ObjectDesc& o : cs.objects) low = std::min(low, o.sphere.center.z - o.sphere.radius);
                zw = low - 0.01 * h;
            } else {  // every disk right of the window
                double left = std::numeric_limits<double>::infinity();
                for (const ObjectDesc& o : cs.objects) left = std::min(left, o.sphere.center.x - o.sphere.radius);
                const double shift = 1.01 * w + cs.view.vp.pixel_size - left;
                for (ObjectDesc& o : cs.objects) o.sphere.center.x += shift;
            }
            break;
        default: break;
    }
    if (kind == Kind::grazing) {
        add_grazing(rng, cs, 20 + rng.below(180), h);
    } else if (kind != Kind::nothing && rng.chance(0.5)) {
        add_grazing(rng, cs, 1 + std::min(n / 20, 20), h);
    }
    if (kind != Kind::nothing) add_planes_and_epsilon(rng, cs, cc, h);
    return cs;
}

/// A pinhole view of a random scene of about n spheres of the given kind.
CullCase random_pinhole(Rng& rng, Kind kind, int n) {
    const auto [hres, vres] = random_size(rng, n);
    const double scale = std::pow(10.0, rng.uniform(-2, 3));
    const double h = scale * rng.log_uniform(0.3, 2);
    const Vec3 cc = scaled(rng.in_cube(1), 2 * scale);
    CullCase cs{"", {}, random_cloud(rng, kind, n, cc, h), 1e-6};
    Vec3 eye, look;
    if (kind == Kind::outside) {
        eye = axpy(cc, h * rng.uniform(1.8, 6), rng.unit_vector()), look = axpy(cc, 0.5 * h, rng.in_cube(1));
    } else if (kind == Kind::nothing) {  // looking away from the cloud, which lies wholly behind the eye's plane
        double reach = 0;
        for (const ObjectDesc& o : cs.objects) {
            const Vec3 f = minus(o.sphere.center, cc);
            reach = std::max(reach, std::sqrt(dot(f, f)) + o.sphere.radius);
        }
        const Vec3 away = rng.unit_vector();
        eye = axpy(cc, 1.05 * reach + 0.01 * h, away), look = axpy(eye, h, away);
    } else {
        eye = axpy(cc, 0.8 * h, rng.in_cube(1)), look = axpy(eye, h * rng.log_uniform(0.1, 3), rng.unit_vector());
    }
    lanecast::PinholeCamera cam{eye, look, rng.unit_vector(), rng.log_uniform(0.5, 2000), rng.log_uniform(0.25, 8)};
    while (!lanecast::check_camera({lanecast::Projection::pinhole, cam}).empty()) cam.up = rng.unit_vector();
    // Half the view's width over d: tan of half its angle, ~6° to ~76°.
    cs.view = pinhole_view(hres, vres, cam.distance * cam.zoom * rng.log_uniform(0.1, 4) / (0.5 * hres), cam);
    const Basis b = basis_of(cam);
    switch (kind) {
        case Kind::in_sphere:  // spheres holding the eye, some with a sphere nested inside
            for (int i = 0, m = 1 + rng.below(3); i < m; ++i) {
                const double r = h * rng.log_uniform(0.02, 2);
                const Vec3 c = axpy(eye, r * rng.uniform(0, 0.9), rng.unit_vector());
                insert_randomly(rng, cs.objects, sphere(c, r));
                if (rng.chance(0.5)) insert_randomly(rng, cs.objects, sphere(c, 0.5 * r));
            }
            break;
        case Kind::crossing:  // across the plane through the eye (+w is behind it)
            for (int i = 0, m = 1 + n / 4; i < m; ++i) {
                const double r = random_radius(rng, kind, 2 * h / std::cbrt(double(n)));
                const double depth = rng.chance(0.5) ? r * rng.uniform(-1, 1) : r + h * rng.uniform(0.01, 2);
                const Vec3 c = axpy(axpy(axpy(eye, rng.uniform(-h, h), b.u), rng.uniform(-h, h), b.v), depth, b.w);
                insert_randomly(rng, cs.objects, sphere(c, r));
            }
            break;
        case Kind::nested: add_nested_and_duplicates(rng, cs.objects, 1 + n / 8); break;
        default: break;
    }
    if (kind == Kind::grazing) {
        add_grazing(rng, cs, 20 + rng.below(180), h);
    } else if (kind != Kind::nothing && rng.chance(0.5)) {
        add_grazing(rng, cs, 1 + std::min(n / 20, 20), h);
    }
    if (kind != Kind::nothing) add_planes_and_epsilon(rng, cs, cc, h);
    return cs;
}

void random_views(bool pinhole, const char* test) {
    static constexpr int kCounts[] = {2, 5, 12, 33, 90, 250, 700, 1500, 3000};
    const std::uint64_t seed = test_seed();
    const int cases = sanitized_count(4 * kKinds, 4);
    Tally tally;
    int failing = 0;
    for (int k = 0; k < cases; ++k) {
        Rng rng(seed + 0x9e3779b97f4a7c15ull * std::uint64_t(2 * k + (pinhole ? 1 : 0) + 1));
        const Kind kind = Kind(k % kKinds);
        const int n = kCounts[rng.below(9)];
        CullCase cs = pinhole ? random_pinhole(rng, kind, n) : random_orthographic(rng, kind, n);
        int spheres = 0;
        for (const ObjectDesc& o : cs.objects) spheres += o.is_sphere;
        std::ostringstream label;
        label << kind_name(kind) << ", " << spheres << " spheres, " << cs.objects.size() - std::size_t(spheres)
             << " planes, epsilon " << cs.epsilon;
        cs.name = label.str();
        const std::string where = "seed " + std::to_string(seed) + " case " + std::to_string(k);
        const long before = tally.differing;
        PathRun run;
        run.threads = kThreads[std::size_t(k) % 4], run.reference_isa = std::size_t(k);
        compare_paths(cs, run, where, tally, [&](const PathFrames& f, const std::string& what) {
            if (kind == Kind::nothing) {
                EXPECT_EQ(hits_in(f.unbinned), 0) << what << ": the case must show nothing";
            }
        });
        if (tally.differing > before && ++failing == 3) {
            ADD_FAILURE() << "three cases differ: the remaining " << cases - k - 1 << " are skipped";
            break;
        }
    }
    print_tally(test, tally);
    EXPECT_GT(tally.hits, tally.pixels / 5) << "most cases must show something to mean something";
}

TEST(RenderCullRandom, OrthographicViewsEqualOnEveryPath) { random_views(false, "random orthographic views"); }

TEST(RenderCullRandom, PinholeViewsEqualOnEveryPath) { random_views(true, "random pinhole views"); }

// One scene, built once per ISA, rendered through a sequence of views that alternate camera,
// precision and thread count: whatever the culled path keeps with a scene between renders (as
// the orthographic binning keeps its front-to-back order) must not carry one view's answers into
// the next.
TEST(RenderCullRandom, OneSceneManyViews) {
    const std::uint64_t seed = test_seed();
    Rng rng(seed + 99);
    std::vector<ObjectDesc> objects = random_cloud(rng, Kind::outside, sanitized_count(2000), {0, 0, 0}, 100);
    add_nested_and_duplicates(rng, objects, 40);
    std::vector<CullView> views;
    for (int k = 0; k < 6; ++k) {
        const int hres = 24 + rng.below(60), vres = 16 + rng.below(50);
        if (k % 2 == 0) {
            views.push_back(ortho_view(hres, vres, 240.0 / hres * rng.log_uniform(0.3, 1.5), rng.uniform(-60, 160)));
        } else {
            const Vec3 eye = scaled(rng.unit_vector(), rng.uniform(20, 400));
            lanecast::PinholeCamera cam{eye, scaled(rng.in_cube(1), 30), rng.unit_vector(), 100, rng.log_uniform(0.5, 3)};
            while (!lanecast::check_camera({lanecast::Projection::pinhole, cam}).empty()) cam.up = rng.unit_vector();
            views.push_back(pinhole_view(hres, vres, 200.0 / hres * cam.zoom * rng.log_uniform(0.3, 2), cam));
        }
    }
    long differing = 0;
    const std::vector<Config> configs = all_configs();
    for (std::size_t ci = 0; ci < configs.size(); ++ci) {
        const Config& c = configs[ci];
        auto bvh = builder_for(objects, c).accel(lanecast::Accel::bvh).build();
        auto flat = builder_for(objects, c).accel(lanecast::Accel::none).build();
        ASSERT_TRUE(bvh.has_value() && flat.has_value());
        for (int pass = 0; pass < 2; ++pass)  // and the same views again, now with whatever the first pass left
            for (std::size_t k = 0; k < views.size(); ++k) {
                const Precision p = (k / 2 + std::size_t(pass)) % 2 == 0 ? Precision::f32 : Precision::f64;
                const int threads = (k + std::size_t(pass)) % configs.size() == ci ? kThreads[1 + (k + ci) % 3] : 1;
                const std::string what = "seed " + std::to_string(seed) + " view " + std::to_string(k) + " pass " +
                                         std::to_string(pass) + " | " + view_label(views[k]) + " | " + precision_label(p) + " " +
                                         describe(c) + " | culled on " + std::to_string(threads) + " threads";
                const Frame unbinned = render_view(*flat, views[k], p, false, 1);
                differing += count_differences(render_view(*bvh, views[k], p, true, threads), unbinned, what + ": culled vs unbinned");
                differing += count_differences(render_view(*flat, views[k], p, true, 1), unbinned, what + ": binned vs unbinned");
                EXPECT_GT(hits_in(unbinned), 0) << what << ": the view must show something";
            }
    }
    EXPECT_EQ(differing, 0) << "pixels that differ over all views";
}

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
            run.threads = kThreads[std::size_t(k) % 4], run.reference_isa = std::size_t(k);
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
            run.threads = kThreads[std::size_t(k) % 4], run.reference_isa = std::size_t(k);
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
                run.threads = kThreads[std::size_t(k) % 4], run.reference_isa = std::size_t(k);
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

}  // namespace cull
}  // namespace lctest
