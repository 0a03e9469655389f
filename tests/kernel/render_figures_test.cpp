// The chapter's figures (the built-in scenes, data from /work/shared/scenes) rendered by the
// kernel — float and double, both formulations, every ISA — against World::render_scene of the
// scalar reference in double: ids and 8-bit display bytes may differ only at silhouettes
// (a pixel with a 4-neighbour of another id in the reference), at most a measured count.
#include "oracle.hpp"
#include "render_support.hpp"

#include <lanecast/scenefile/builtin_scenes.hpp>

#include <cmath>
#include <iostream>
#include <map>

namespace lctest {
namespace {

using lanecast::Frame;

// Most silhouette pixels any (figure, precision, formulation) may differ by, ids and bytes
// alike. Measured: 0 for every figure, precision and formulation — the figures' centres and
// radii are integers and the pixel centres multiples of 1/4, so Δ = r² − fx² − fy² (and the
// textbook's b² − 4ac) is exact even in float: no pixel lies in an ambiguity band.
constexpr long kMaxSilhouetteMismatches = 0;
// Relative t difference to the double reference (double inputs) where ids agree. Measured:
// float 1.13e-6 (Figure 3.20's plane normal (0, 1, 1)/√2 rounded to float is another plane),
// double 4.7e-16 (stable: fz − √Δ vs c/q; textbook: 0, bit for bit).
constexpr double kMaxRelTFloat = 4e-6;
constexpr double kMaxRelTDouble = 2e-15;

const char* const kFigures[] = {"chapter3-opener", "fig3-18-red-sphere", "fig3-20-two-spheres-plane",
                                "fig3-21-two-spheres-plane-300"};

// The reference's render of a figure in double, per formulation (computed once).
const scalar_ref::RenderOutput<double>& reference(const std::string& figure, lanecast::Quadratic q) {
    static std::map<std::pair<std::string, lanecast::Quadratic>, scalar_ref::RenderOutput<double>> cache;
    const auto key = std::make_pair(figure, q);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    auto desc = lanecast::scenefile::load_builtin(figure);
    EXPECT_TRUE(desc.has_value()) << desc.error();
    auto scene = lanecast::scenefile::build_scene(*desc, lanecast::Precisions::both, q);
    EXPECT_TRUE(scene.has_value()) << scene.error();
    auto world = make_ref_world<double, double>(*scene, q);
    world->vp.set_hres(desc->view.hres);
    world->vp.set_vres(desc->view.vres);
    world->vp.set_pixel_size(desc->view.pixel_size);
    world->vp.set_gamma(desc->view.gamma);
    world->vp.set_zw(desc->view.zw);
    return cache[key] = world->render_scene();
}

struct Mismatches {
    long ids = 0, id_outside_silhouette = 0, bytes = 0, bytes_outside_silhouette = 0;
    double max_rel_t = 0;
};

Mismatches compare(const Frame& f, const lanecast::Image8& img, const scalar_ref::RenderOutput<double>& ref) {
    Mismatches m;
    for (std::size_t i = 0; i < ref.id.size(); ++i) {
        const bool edge = is_silhouette(ref.id, ref.hres, ref.vres, i);
        if (f.id[i] != ref.id[i]) ++m.ids, m.id_outside_silhouette += !edge;
        else if (f.id[i] >= 0) m.max_rel_t = std::max(m.max_rel_t, std::fabs(f.t[i] - ref.t[i]) / ref.t[i]);
        const int row = int(i / std::size_t(ref.hres)), col = int(i % std::size_t(ref.hres));
        const std::size_t k = ref.rgb8_offset(row, col);
        if (!std::equal(img.rgb.begin() + std::ptrdiff_t(k), img.rgb.begin() + std::ptrdiff_t(k + 3), ref.rgb8.begin() + std::ptrdiff_t(k)))
            ++m.bytes, m.bytes_outside_silhouette += !edge;
    }
    return m;
}

TEST(RenderFigures, KernelMatchesReferenceExceptAtSilhouettes) {
    for (const char* figure : kFigures) {
        SCOPED_TRACE(figure);
        auto desc = lanecast::scenefile::load_builtin(figure);
        ASSERT_TRUE(desc.has_value()) << desc.error();
        for_each_config([&](const Config& c) {
            const auto& ref = reference(figure, c.quadratic);
            auto scene = lanecast::scenefile::build_scene(*desc, lanecast::Precisions::both, c.quadratic, c.isa);
            ASSERT_TRUE(scene.has_value()) << scene.error();
            for (const auto precision : {lanecast::Precision::f32, lanecast::Precision::f64}) {
                const char* pname = precision == lanecast::Precision::f32 ? "float" : "double";
                SCOPED_TRACE(pname);
                const Frame f = render_or_fail(*scene, desc->view, {precision});
                ASSERT_EQ(f.id.size(), ref.id.size());
                const lanecast::Image8 img = lanecast::display(f, desc->view.gamma);
                ASSERT_EQ(img.rgb.size(), ref.rgb8.size());
                const Mismatches m = compare(f, img, ref);
                if (c.isa == lanecast::supported_isas().front())
                    std::cout << "[measured] " << figure << " " << pname << " " << name(c.quadratic) << ": " << m.ids
                              << " id and " << m.bytes << " byte mismatches (all at silhouettes: "
                              << (m.id_outside_silhouette + m.bytes_outside_silhouette == 0 ? "yes" : "NO")
                              << "), max relative t difference " << m.max_rel_t << "\n";
                EXPECT_EQ(m.id_outside_silhouette, 0);
                EXPECT_EQ(m.bytes_outside_silhouette, 0);
                EXPECT_LE(m.ids, kMaxSilhouetteMismatches);
                EXPECT_LE(m.bytes, kMaxSilhouetteMismatches);
                EXPECT_LE(m.max_rel_t, precision == lanecast::Precision::f32 ? kMaxRelTFloat : kMaxRelTDouble);
                lanecast::Image8 direct;
                ASSERT_EQ(lanecast::render_image(direct, *scene, desc->view, {precision}), lanecast::Status::ok);
                EXPECT_TRUE(direct.width == img.width && direct.height == img.height && direct.rgb == img.rgb)
                    << "render_image must equal display(render(...)) byte for byte";
            }
        });
    }
}

// Figure 3.18: the red disk is exactly the pixel centres with x² + y² ≤ 85² (tangent = hit),
// counted here in integers: x = c − 99.5, so (2c − 199)² + (2r − 199)² ≤ 170².
TEST(RenderFigures, RedDiskHasExactPixelCount) {
    long want = 0;
    for (int r = 0; r < 200; ++r)
        for (int c = 0; c < 200; ++c) want += (2 * c - 199) * (2 * c - 199) + (2 * r - 199) * (2 * r - 199) <= 170 * 170;
    auto desc = lanecast::scenefile::load_builtin("fig3-18-red-sphere");
    ASSERT_TRUE(desc.has_value()) << desc.error();
    ASSERT_EQ(desc->view.hres, 200);
    for_each_config([&](const Config& c) {
        auto scene = lanecast::scenefile::build_scene(*desc, lanecast::Precisions::both, c.quadratic, c.isa);
        ASSERT_TRUE(scene.has_value()) << scene.error();
        for (const auto precision : {lanecast::Precision::f32, lanecast::Precision::f64}) {
            const Frame f = render_or_fail(*scene, desc->view, {precision});
            long got = 0;
            for (const int id : f.id) got += id == 0;
            EXPECT_EQ(got, want) << (precision == lanecast::Precision::f32 ? "float" : "double");
        }
    });
    EXPECT_EQ(long(reference("fig3-18-red-sphere", lanecast::Quadratic::stable).id.size()), 200l * 200l);
    long ref = 0;
    for (const int id : reference("fig3-18-red-sphere", lanecast::Quadratic::stable).id) ref += id == 0;
    EXPECT_EQ(ref, want) << "the reference";
}

}  // namespace
}  // namespace lctest
