// The pinhole binning's parallel passes (kernel/src/render/pinhole/pinhole_bins.cpp: chunks of the depth order,
// tile rows filled by the thread that renders them) give the same bits for any number of
// threads, equal to the unbinned render (docs/design.md §13), on scenes of 10^5 spheres: above
// the 4096 from which those passes run in parallel, and above the BVH crossover, so the sphere
// arrays are in leaf order, not id order.
#include "render_support.hpp"
#include "sanitized.hpp"

#include <lanecast/scenefile/random_scene.hpp>

namespace lctest {
namespace {

using lanecast::Frame;

template <class T>
class PinholeBinningThreads : public ::testing::Test {};
TYPED_TEST_SUITE(PinholeBinningThreads, RealTypes, RealTypeNames);

// The benchmarks' pinhole view of the random cube (x, y within ±100, z from −200 to 50).
lanecast::RenderOptions pinhole(lanecast::Precision p, int threads, bool binning) {
    lanecast::RenderOptions opt;
    opt.precision = p, opt.threads = threads, opt.binning = binning;
    opt.camera.projection = lanecast::Projection::pinhole;
    opt.camera.pinhole = lanecast::PinholeCamera{{0, 0, 300}, {0, 0, -75}, {0, 1, 0}, 200, 1};
    return opt;
}

TYPED_TEST(PinholeBinningThreads, EveryThreadCountGivesTheSameBits) {
    const lanecast::ViewPlane vp = lanecast::scenefile::make_random_scene(1, 1).view;  // the scene's own 400×400
    const Frame one = render_or_fail(random_100000(), vp, pinhole(precision_of<TypeParam>(), 1, true));
    EXPECT_GT(hits_in(one), long(vp.hres) * vp.vres / 2) << "the scene must be visible to mean something";
    for (const int threads : {2, 3, 5}) {
        SCOPED_TRACE(std::to_string(threads) + " threads");
        const Frame more = render_or_fail(random_100000(), vp, pinhole(precision_of<TypeParam>(), threads, true));
        EXPECT_EQ(count_differences(one, more, "binned, 1 thread vs more"), 0);
    }
}

// A view the unbinned kernel can afford over 10^5 spheres: 50×40 wide pixels over the whole cube
// (each ray passes hundreds of spheres), and the eye moved into the cube (spheres around it,
// straddling its plane and behind it).
TYPED_TEST(PinholeBinningThreads, EqualsUnbinnedAtAnyThreadCount) {
    lanecast::ViewPlane full;
    full.hres = 50, full.vres = 40, full.pixel_size = 4;
    const lanecast::ViewPlane vp = sanitized_view(full);
    for (const lanecast::Vec3 eye : {lanecast::Vec3{0, 0, 300}, lanecast::Vec3{3, -2, -60}}) {
        SCOPED_TRACE("eye z " + std::to_string(eye.z));
        lanecast::RenderOptions opt = pinhole(precision_of<TypeParam>(), 1, false);
        opt.camera.pinhole.eye = eye;
        const Frame unbinned = render_or_fail(random_100000(), vp, opt);
        EXPECT_GT(hits_in(unbinned), long(vp.hres) * vp.vres / 2);
        for (const int threads : {1, 2, 3}) {
            SCOPED_TRACE(std::to_string(threads) + " threads");
            opt.threads = threads, opt.binning = true;
            EXPECT_EQ(count_differences(render_or_fail(random_100000(), vp, opt), unbinned, "binned vs unbinned"), 0);
        }
    }
}

// 10^5 spheres, one on each pixel's ray of a 400×250 pinhole view, at a distance scattered by a
// fixed LCG, each a third of a pixel across: every sphere is seen at its own pixel, so a sphere
// the binning drops or lists in the wrong tile shows (in the random cube most are hidden).
TYPED_TEST(PinholeBinningThreads, EverySphereOfAGridIsSeen) {
    lanecast::ViewPlane vp;
    vp.hres = 400, vp.vres = 250, vp.pixel_size = 0.5;
    const lanecast::RenderOptions base = pinhole(precision_of<TypeParam>(), 1, true);
    const lanecast::PinholeCamera& cam = base.camera.pinhole;
    lanecast::SceneBuilder b;
    std::uint64_t state = 12345;
    for (int r = 0; r < vp.vres; ++r)
        for (int c = 0; c < vp.hres; ++c) {
            state = state * 6364136223846793005ull + 1442695040888963407ull;  // Knuth's MMIX LCG
            const double s = 100 + 300 * double(state >> 11) * 0x1p-53;
            const lanecast::Ray<double> ray = lanecast::pinhole_ray<double>(cam, vp, r, c);
            const double radius = s * (vp.pixel_size / cam.distance) / 6;
            b.add(lanecast::SphereDesc{{ray.ox + s * ray.dx, ray.oy + s * ray.dy, ray.oz + s * ray.dz}, radius, {1, 1, 1}});
        }
    auto scene = b.build();
    ASSERT_TRUE(scene.has_value()) << scene.error();
    for (const int threads : {1, 2, 3}) {
        SCOPED_TRACE(std::to_string(threads) + " threads");
        lanecast::RenderOptions opt = base;
        opt.threads = threads;
        const Frame f = render_or_fail(*scene, vp, opt);
        ASSERT_EQ(f.id.size(), std::size_t(vp.hres) * std::size_t(vp.vres));
        long wrong = 0;
        for (std::size_t i = 0; i < f.id.size(); ++i) wrong += f.id[i] != int(i);
        EXPECT_EQ(wrong, 0) << "pixels not showing their own sphere";
    }
}

}  // namespace
}  // namespace lctest
