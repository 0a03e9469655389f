#include "render_support.hpp"

#include <lanecast/scenefile/random_scene.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace lctest {

RenderScene random_render_scene(Rng& rng, const std::string& name, lanecast::ViewPlane vp, int spheres, int planes) {
    RenderScene out{name, vp, {}, 1e-6};
    const double w = 0.5 * vp.pixel_size * vp.hres, h = 0.5 * vp.pixel_size * vp.vres, size = std::max(w, h);
    for (int i = 0; i < spheres; ++i) {
        const double r = rng.log_uniform(0.1 * vp.pixel_size, std::max(0.5 * size, 0.2 * vp.pixel_size));
        const lanecast::Vec3 c{rng.uniform(-1.3 * w, 1.3 * w), rng.uniform(-1.3 * h, 1.3 * h),
                               vp.zw - rng.uniform(-0.5, 3) * size};
        out.objects.push_back(sphere(c, r));
        out.objects.back().sphere.color = {float(rng.unit()), float(rng.unit()), float(rng.unit())};
    }
    for (int i = 0; i < planes; ++i) {
        const lanecast::Vec3 n = rng.unit_vector();
        const std::size_t at = std::size_t(rng.below(int(out.objects.size()) + 1));
        out.objects.insert(out.objects.begin() + std::ptrdiff_t(at),
                           plane({0, 0, vp.zw - rng.uniform(0.5, 3) * size}, {n.x, n.y, std::fabs(n.z) + 0.1}));
    }
    return out;
}

namespace {

// True if the scene's first sphere certainly covers a pixel centre, seen from in front: its
// centre lies inside the window and below zw, and r ≥ the pixel size (> the half-diagonal to the
// nearest pixel centre).
bool covers_a_pixel(const RenderScene& rs) {
    const lanecast::SphereDesc& s = rs.objects.front().sphere;
    const double w = 0.5 * rs.vp.pixel_size * rs.vp.hres, h = 0.5 * rs.vp.pixel_size * rs.vp.vres;
    return std::fabs(s.center.x) < w && std::fabs(s.center.y) < h && s.center.z < rs.vp.zw && s.radius >= rs.vp.pixel_size;
}

}  // namespace

std::vector<RenderScene> render_sweep(std::uint64_t seed) {
    Rng rng(seed);
    auto view = [](int hres, int vres, double s, double zw) {
        lanecast::ViewPlane vp;
        vp.hres = hres, vp.vres = vres, vp.pixel_size = s, vp.zw = zw;
        return vp;
    };
    std::vector<RenderScene> out;
    // Redrawn until its sphere covers a pixel centre from in front of the view plane (centre in
    // the window, below zw, r ≥ one pixel), so that comparing renders of it compares something:
    // on 24 of seeds 1..30 the first draw lay outside the window or behind the plane.
    out.push_back(random_render_scene(rng, "37x23 1 sphere", view(37, 23, 1, 100), 1, 0));
    while (!covers_a_pixel(out.back())) out.back() = random_render_scene(rng, "37x23 1 sphere", view(37, 23, 1, 100), 1, 0);
    out.push_back(random_render_scene(rng, "37x23 40 spheres + 2 planes", view(37, 23, 1, 100), 40, 2));
    out.push_back(random_render_scene(rng, "1x1 9 spheres", view(1, 1, 1, 100), 9, 0));
    out.push_back(random_render_scene(rng, "23x17 planes only", view(23, 17, 1, 100), 0, 2));
    out.push_back(random_render_scene(rng, "200x3 s=0.5 300 spheres + 1 plane", view(200, 3, 0.5, 100), 300, 1));
    out.push_back(random_render_scene(rng, "64x48 huge pixels s=1e4 200 spheres", view(64, 48, 1e4, 1e5), 200, 0));
    out.push_back(random_render_scene(rng, "13x70 s=1e-3 zw=-7 50 spheres + 3 planes", view(13, 70, 1e-3, -7), 50, 3));
    out.push_back(random_render_scene(rng, "100x90 s=0.37 2000 spheres", view(100, 90, 0.37, 100), 2000, 0));
    out.push_back(random_render_scene(rng, "96x80 2000 spheres + 2 planes", view(96, 80, 1, 100), 2000, 2));
    out.push_back(random_render_scene(rng, "50x40 epsilon 20, 300 spheres", view(50, 40, 1, 100), 300, 0));
    out.back().epsilon = 20;
    // Pixels of 4 put the spheres and the plane up to 200 below the plane, beyond epsilon 70
    // (with pixels of 1 everything lay within 57: on most seeds the render was empty).
    out.push_back(random_render_scene(rng, "31x33 s=4 epsilon 70, 100 spheres + 1 plane", view(31, 33, 4, 0), 100, 1));
    out.back().epsilon = 70;
    return out;
}

lanecast::Frame render_or_fail(const lanecast::Scene& scene, const lanecast::ViewPlane& vp,
                               const lanecast::RenderOptions& opt) {
    auto frame = lanecast::render(scene, vp, opt);
    EXPECT_TRUE(frame.has_value()) << frame.error();
    return frame.has_value() ? std::move(frame).value() : lanecast::Frame{};
}

long count_differences(const lanecast::Frame& a, const lanecast::Frame& b, const std::string& what) {
    EXPECT_EQ(a.id.size(), b.id.size()) << what;
    long n = 0;
    for (std::size_t i = 0; i < std::min(a.id.size(), b.id.size()); ++i) {
        if (a.id[i] == b.id[i] && same_bits(a.t[i], b.t[i])) continue;
        if (++n <= 5)
            ADD_FAILURE() << what << ": pixel (row " << i / std::size_t(a.hres) << ", column " << i % std::size_t(a.hres)
                          << "): id " << a.id[i] << " t " << a.t[i] << " vs id " << b.id[i] << " t " << b.t[i];
    }
    return n;
}

bool is_silhouette(const std::vector<int>& id, int hres, int vres, std::size_t i) {
    const int r = int(i / std::size_t(hres)), c = int(i % std::size_t(hres));
    auto differs = [&](int rr, int cc) {
        return rr >= 0 && rr < vres && cc >= 0 && cc < hres && id[std::size_t(rr) * std::size_t(hres) + std::size_t(cc)] != id[i];
    };
    return differs(r - 1, c) || differs(r + 1, c) || differs(r, c - 1) || differs(r, c + 1);
}

const lanecast::Scene& random_100000() {
    static const lanecast::Scene scene = lanecast::scenefile::make_random_scene(100000, 100000).builder.build().value();
    return scene;
}

long hits_in(const lanecast::Frame& f) {
    long hits = 0;
    for (const int id : f.id) hits += id >= 0;
    return hits;
}

}  // namespace lctest
