// Pinhole renders of the chapter's figures from the eyes of figure_cameras (inside a sphere,
// among the spheres, far away, looking up, zoomed, oblique) against the scalar reference's
// Pinhole camera (Suffern ch. 8) in double: ids and display bytes agree pixel for pixel except
// at silhouettes (a pixel with a 4-neighbour of another id in the reference), at most a measured
// count; where ids agree, t agrees within a measured relative bound.
#include "oracle.hpp"
#include "pinhole_support.hpp"
#include "render_support.hpp"
#include "sanitized.hpp"

#include <lanecast/scenefile/builtin_scenes.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace lctest {
namespace {

// Bounds per (formulation, precision), measured over every figure × camera (printed as
// [measured]; the largest in parentheses). The kernel's rays are the reference's up to rounding
// (u, v, w and the normalization in T), which moves a silhouette by a pixel where a ray grazes.
struct Bounds {
    long silhouette;  ///< id mismatches, all at silhouettes
    double rel_t;     ///< relative t difference where ids agree
};
constexpr Bounds kStableFloat{2, 1e-4};       // (1 at the far camera; 3.2e-5 from the cluster's near hits)
constexpr Bounds kStableDouble{0, 1e-12};     // (0; 1.1e-13)
constexpr Bounds kTextbookFloat{4, 1e-3};     // (3; 3.8e-4: b² − 4ac cancels)
constexpr Bounds kTextbookDouble{0, 1e-10};   // (0; 1.5e-11)
// Not compared: the textbook formulation in float from the far camera (|f| ≈ 2e4, so b² and 4ac
// are ~1.6e9·r² apart from their difference): docs/design.md §6's known float limit, which the
// stable formulation fixes (it is compared from the same camera).
bool documented_limit(lanecast::Quadratic q, bool f32, const std::string& camera) {
    return q == lanecast::Quadratic::textbook && f32 && camera == "far";
}

const char* const kReferenceFigures[] = {"chapter3-opener", "fig3-18-red-sphere", "fig3-20-two-spheres-plane",
                                "fig3-21-two-spheres-plane-300"};

scalar_ref::RenderOutput<double> reference(const lanecast::Scene& scene, const lanecast::ViewPlane& vp,
                                           const lanecast::PinholeCamera& cam, lanecast::Quadratic q) {
    auto world = make_ref_world<double, double>(scene, q);
    world->vp.set_hres(vp.hres);
    world->vp.set_vres(vp.vres);
    world->vp.set_pixel_size(vp.pixel_size);
    world->vp.set_gamma(vp.gamma);
    auto pin = std::make_unique<scalar_ref::Pinhole<double>>();
    pin->set_eye({cam.eye.x, cam.eye.y, cam.eye.z});
    pin->set_lookat({cam.look_at.x, cam.look_at.y, cam.look_at.z});
    pin->set_up_vector({cam.up.x, cam.up.y, cam.up.z});
    pin->set_view_distance(cam.distance);
    pin->set_zoom(cam.zoom);
    pin->compute_uvw();
    world->set_camera(std::move(pin));
    return world->render_scene();
}

struct Mismatch {
    long ids = 0, outside = 0, bytes = 0, bytes_outside = 0, hits = 0;
    double max_rel_t = 0;
};

Mismatch compare(const lanecast::Frame& f, const lanecast::Image8& img, const scalar_ref::RenderOutput<double>& ref) {
    Mismatch m;
    for (std::size_t i = 0; i < ref.id.size(); ++i) {
        const bool edge = is_silhouette(ref.id, ref.hres, ref.vres, i);
        m.hits += ref.id[i] >= 0;
        if (f.id[i] != ref.id[i]) ++m.ids, m.outside += !edge;
        else if (f.id[i] >= 0) m.max_rel_t = std::max(m.max_rel_t, std::fabs(f.t[i] - ref.t[i]) / ref.t[i]);
        const std::size_t k = ref.rgb8_offset(int(i / std::size_t(ref.hres)), int(i % std::size_t(ref.hres)));
        if (!std::equal(ref.rgb8.begin() + std::ptrdiff_t(k), ref.rgb8.begin() + std::ptrdiff_t(k + 3), img.rgb.begin() + std::ptrdiff_t(k)))
            ++m.bytes, m.bytes_outside += !edge;
    }
    return m;
}

TEST(PinholeReference, FiguresMatchTheReferenceExceptAtSilhouettes) {
    for (const char* figure : kReferenceFigures)
        for (auto q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook}) {
            auto desc = lanecast::scenefile::load_builtin(figure);
            ASSERT_TRUE(desc.has_value()) << desc.error();
            auto scene = lanecast::scenefile::build_scene(*desc, lanecast::Precisions::both, q);
            ASSERT_TRUE(scene.has_value()) << scene.error();
            const lanecast::ViewPlane view = sanitized_view(desc->view);
            for (const NamedCamera& cam : figure_cameras()) {
                const auto ref = reference(*scene, view, cam.camera, q);
                for (auto p : {lanecast::Precision::f32, lanecast::Precision::f64}) {
                    const bool f32 = p == lanecast::Precision::f32;
                    const std::string what = std::string(figure) + (q == lanecast::Quadratic::stable ? " stable" : " textbook") +
                                             " camera " + cam.name + (f32 ? " float" : " double");
                    lanecast::RenderOptions opt;
                    opt.precision = p;
                    opt.camera = {lanecast::Projection::pinhole, cam.camera};
                    const lanecast::Frame f = render_or_fail(*scene, view, opt);
                    lanecast::Image8 img;
                    ASSERT_EQ(lanecast::render_image(img, *scene, view, opt), lanecast::Status::ok);
                    ASSERT_EQ(f.id.size(), ref.id.size());
                    const Mismatch m = compare(f, img, ref);
                    const bool stable = q == lanecast::Quadratic::stable;
                    const Bounds bound = stable ? (f32 ? kStableFloat : kStableDouble) : (f32 ? kTextbookFloat : kTextbookDouble);
                    std::cout << "[measured] " << what << ": " << m.hits << " hit pixels, " << m.ids << " id / " << m.bytes
                              << " byte mismatches (" << m.outside + m.bytes_outside << " outside silhouettes), max rel t "
                              << m.max_rel_t << "\n";
                    if (documented_limit(q, f32, cam.name)) continue;
                    EXPECT_EQ(m.outside, 0) << what;
                    EXPECT_EQ(m.bytes_outside, 0) << what;
                    EXPECT_LE(m.ids, bound.silhouette) << what;
                    EXPECT_LE(m.bytes, bound.silhouette) << what;
                    EXPECT_LE(m.max_rel_t, bound.rel_t) << what;
                }
            }
        }
}

}  // namespace
}  // namespace lctest
