// The culled render against the per-view binning and the unbinned reference (render_cull_support.hpp)
// on randomized views of random scenes (seeded: LANECAST_TEST_SEED; the seed, case, view,
// precision, ISA and threads are printed with the first differing pixels): the eye outside a
// cloud, inside it, inside a sphere; spheres straddling the eye's plane and behind it; nested
// and duplicated spheres (the lower id wins); radii over six decades; spheres grazing pixels'
// rays by a few ulps (where the margins of the binning and of the culled walk decide); planes;
// nothing hit. And one scene through a sequence of views (nothing carried between renders).
#include "render_cull_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace lctest {
namespace cull {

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

/// What every kind but `nothing` adds to a cloud of about n spheres around cc of half-size h:
/// grazing spheres (many for `grazing`, a few in half the other cases), then planes and epsilon.
void add_grazing_and_planes(Rng& rng, CullCase& cs, Kind kind, int n, const Vec3& cc, double h) {
    if (kind == Kind::grazing) {
        add_grazing(rng, cs, 20 + rng.below(180), h);
    } else if (kind != Kind::nothing && rng.chance(0.5)) {
        add_grazing(rng, cs, 1 + std::min(n / 20, 20), h);
    }
    if (kind != Kind::nothing) add_planes_and_epsilon(rng, cs, cc, h);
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
    add_grazing_and_planes(rng, cs, kind, n, cc, h);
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
    add_grazing_and_planes(rng, cs, kind, n, cc, h);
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
        run.threads = kThreads[std::size_t(k) % kThreadCounts], run.reference_isa = std::size_t(k);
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
                const int threads = (k + std::size_t(pass)) % configs.size() == ci ? kThreads[1 + (k + ci) % (kThreadCounts - 1)] : 1;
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

}  // namespace cull
}  // namespace lctest
