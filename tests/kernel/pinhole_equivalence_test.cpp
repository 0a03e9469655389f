// A pinhole render equals the general packet path (Scene::intersect(RayPacket)) on the same rays
// (pinhole_ray): ids identical and t bit for bit, for the chapter's figures seen from every eye of
// figure_cameras, float and double, both formulations, binned and unbinned, 1 and 2 threads.
#include "pinhole_support.hpp"
#include "render_support.hpp"
#include "sanitized.hpp"

#include <lanecast/scenefile/builtin_scenes.hpp>

#include <gtest/gtest.h>

#include <ostream>

namespace lctest {
namespace {

const char* const kFigures[] = {"chapter3-opener", "fig3-18-red-sphere", "fig3-20-two-spheres-plane",
                                "fig3-21-two-spheres-plane-300"};

struct Case {
    std::string figure;
    lanecast::Quadratic quadratic;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.figure << (c.quadratic == lanecast::Quadratic::stable ? " stable" : " textbook"); }

class PinholeEquivalence : public testing::TestWithParam<Case> {};

TEST_P(PinholeEquivalence, RenderEqualsPacketPathOnTheSameRays) {
    const Case& c = GetParam();
    auto desc = lanecast::scenefile::load_builtin(c.figure);
    ASSERT_TRUE(desc.has_value()) << desc.error();
    auto scene = lanecast::scenefile::build_scene(*desc, lanecast::Precisions::both, c.quadratic);
    ASSERT_TRUE(scene.has_value()) << scene.error();
    const lanecast::ViewPlane view = sanitized_view(desc->view);
    for (const NamedCamera& cam : figure_cameras()) {
        lanecast::RenderOptions opt;
        opt.camera = {lanecast::Projection::pinhole, cam.camera};
        for (auto p : {lanecast::Precision::f32, lanecast::Precision::f64}) {
            opt.precision = p;
            const lanecast::Frame want = p == lanecast::Precision::f32
                                             ? packet_path_frame<float>(*scene, view, cam.camera)
                                             : packet_path_frame<double>(*scene, view, cam.camera);
            for (bool binning : {true, false})
                for (int threads : {1, 2}) {
                    opt.binning = binning, opt.threads = threads;
                    const std::string what = c.figure + " camera " + cam.name + (p == lanecast::Precision::f32 ? " float" : " double") +
                                             (binning ? " binned" : " unbinned") + " threads " + std::to_string(threads);
                    const lanecast::Frame got = render_or_fail(*scene, view, opt);
                    EXPECT_EQ(count_differences(got, want, what), 0) << what;
                }
        }
    }
}

std::vector<Case> cases() {
    std::vector<Case> out;
    for (const char* f : kFigures)
        for (auto q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook}) out.push_back({f, q});
    return out;
}

INSTANTIATE_TEST_SUITE_P(Figures, PinholeEquivalence, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<Case>& i) {
                             std::string n = i.param.figure + (i.param.quadratic == lanecast::Quadratic::stable ? "_stable" : "_textbook");
                             for (char& ch : n)
                                 if (ch == '-') ch = '_';
                             return n;
                         });

}  // namespace
}  // namespace lctest
