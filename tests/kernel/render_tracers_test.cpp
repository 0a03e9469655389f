// Rendering is thread-agnostic (1 and 2 threads give identical frames), and the depth, normal
// and id tracers produce finite colours in [0, 1]; the id tracer gives distinct colours to
// distinct ids (docs/design.md §10).
#include "render_support.hpp"

#include <lanecast/scenefile/builtin_scenes.hpp>

#include <cmath>
#include <map>

namespace lctest {
namespace {

using lanecast::Frame;
using lanecast::Tracer;

lanecast::Scene figure_scene(const char* name, lanecast::ViewPlane& vp, lanecast::Quadratic q = lanecast::Quadratic::stable) {
    auto desc = lanecast::scenefile::load_builtin(name);
    EXPECT_TRUE(desc.has_value()) << desc.error();
    vp = desc->view;
    auto scene = lanecast::scenefile::build_scene(*desc, lanecast::Precisions::both, q);
    EXPECT_TRUE(scene.has_value()) << scene.error();
    return std::move(scene).value();
}

bool same_colour(const lanecast::Color& a, const lanecast::Color& b) { return a == b; }

TEST(RenderTracers, OneAndTwoThreadsIdentical) {
    Rng rng(test_seed());
    lanecast::ViewPlane big;
    big.hres = 157, big.vres = 101;
    const RenderScene random = random_render_scene(rng, "157x101 2000 spheres + 1 plane", big, 2000, 1);
    for_each_config([&](const Config& c) {
        lanecast::ViewPlane vp;
        const std::vector<std::pair<lanecast::Scene, lanecast::ViewPlane>> cases = {
            {figure_scene("chapter3-opener", vp, c.quadratic), vp},
            {builder_for(random.objects, c).build().value(), big}};
        for (const auto& [scene, view] : cases)
            for (const auto precision : {lanecast::Precision::f32, lanecast::Precision::f64})
                for (const Tracer tracer : {Tracer::colour, c.isa == lanecast::supported_isas().front() ? Tracer::normal : Tracer::id}) {
                    lanecast::RenderOptions opt{precision, tracer, 1, true};
                    const Frame one = render_or_fail(scene, view, opt);
                    opt.threads = 2;
                    const Frame two = render_or_fail(scene, view, opt);
                    EXPECT_EQ(count_differences(one, two, "threads 1 vs 2"), 0);
                    EXPECT_TRUE(std::equal(one.rgb.begin(), one.rgb.end(), two.rgb.begin(), two.rgb.end(), same_colour))
                        << "tracer colours, threads 1 vs 2";
                }
    });
}

void expect_displayable(const Frame& f, const char* what) {
    long bad = 0;
    for (const lanecast::Color& c : f.rgb)
        for (const float v : {c.r, c.g, c.b})
            if (!(std::isfinite(v) && v >= 0 && v <= 1) && ++bad <= 5) {
                ADD_FAILURE() << what << ": component " << v;
            }
    EXPECT_EQ(bad, 0) << what;
}

TEST(RenderTracers, DepthNormalIdColoursAreFiniteInUnitRange) {
    for (const char* figure : {"chapter3-opener", "fig3-20-two-spheres-plane", "fig3-18-red-sphere"}) {
        SCOPED_TRACE(figure);
        lanecast::ViewPlane vp;
        const lanecast::Scene scene = figure_scene(figure, vp);
        for (const auto precision : {lanecast::Precision::f32, lanecast::Precision::f64})
            for (const Tracer tracer : {Tracer::depth, Tracer::normal, Tracer::id}) {
                const Frame f = render_or_fail(scene, vp, {precision, tracer});
                expect_displayable(f, tracer == Tracer::depth ? "depth" : tracer == Tracer::normal ? "normal" : "id");
                long wrong_background = 0;
                for (std::size_t i = 0; i < f.id.size(); ++i) wrong_background += f.id[i] < 0 && !(f.rgb[i] == scene.background());
                EXPECT_EQ(wrong_background, 0) << "a miss shows the background";
            }
    }
}

TEST(RenderTracers, IdTracerGivesDistinctColoursToDistinctIds) {
    lanecast::ViewPlane vp;
    const lanecast::Scene scene = figure_scene("chapter3-opener", vp);
    const Frame f = render_or_fail(scene, vp, {lanecast::Precision::f32, Tracer::id});
    std::map<int, lanecast::Color> colour_of;
    for (std::size_t i = 0; i < f.id.size(); ++i) {
        if (f.id[i] < 0) continue;
        const auto [it, fresh] = colour_of.emplace(f.id[i], f.rgb[i]);
        if (!fresh) {
            EXPECT_EQ(it->second, f.rgb[i]) << "one colour per id, id " << f.id[i];
        }
    }
    EXPECT_GE(colour_of.size(), 30u) << "most of the 35 spheres are visible";
    for (auto a = colour_of.begin(); a != colour_of.end(); ++a)
        for (auto b = std::next(a); b != colour_of.end(); ++b)
            EXPECT_FALSE(a->second == b->second) << "ids " << a->first << " and " << b->first << " share a colour";
}

// Depth: nearer is brighter, the nearest hit is white. Normal: Figure 3.18's centre pixel
// faces the viewer, n ≈ (0, 0, 1) ↦ (0.5, 0.5, 1).
TEST(RenderTracers, DepthAndNormalMeanWhatTheySay) {
    lanecast::ViewPlane vp;
    const lanecast::Scene scene = figure_scene("chapter3-opener", vp);
    const Frame d = render_or_fail(scene, vp, {lanecast::Precision::f64, Tracer::depth});
    std::vector<std::pair<double, float>> hit;  // (t, grey)
    for (std::size_t i = 0; i < d.id.size(); ++i)
        if (d.id[i] >= 0) hit.emplace_back(d.t[i], d.rgb[i].r);
    ASSERT_FALSE(hit.empty());
    std::sort(hit.begin(), hit.end());
    EXPECT_EQ(hit.front().second, 1.0f) << "the nearest hit is white";
    for (std::size_t i = 1; i < hit.size(); ++i) ASSERT_LE(hit[i].second, hit[i - 1].second) << "farther is darker";

    const lanecast::Scene disk = figure_scene("fig3-18-red-sphere", vp);
    const Frame n = render_or_fail(disk, vp, {lanecast::Precision::f64, Tracer::normal});
    const lanecast::Color centre = n.rgb[std::size_t(100 * vp.hres + 100)];
    EXPECT_NEAR(centre.r, 0.5, 0.01);
    EXPECT_NEAR(centre.g, 0.5, 0.01);
    EXPECT_NEAR(centre.b, 1.0, 0.01);
}

}  // namespace
}  // namespace lctest
