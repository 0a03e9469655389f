// The binning's parallel passes (kernel/src/render/ortho/ortho_bins.cpp: chunks of the scene's cached
// front-to-back order, tile rows filled by the thread that renders them) give the same bits
// for any number of threads, equal to the unbinned render (docs/design.md §10), on the
// benchmark's 10^5-sphere scene: above the 4096 spheres from which those passes run in
// parallel, and above the BVH crossover, so the sphere arrays are in leaf order. And the early
// exit stays exact where the cached order (cz + r in double) and the keys (fz − r in float)
// disagree.
#include "render_support.hpp"
#include "sanitized.hpp"

#include <lanecast/scenefile/random_scene.hpp>

namespace lctest {
namespace {

using lanecast::Frame;

template <class T>
class RenderBinningThreads : public ::testing::Test {};
TYPED_TEST_SUITE(RenderBinningThreads, RealTypes, RealTypeNames);

template <class T>
Frame render_with(const lanecast::ViewPlane& vp, int threads, bool binning) {
    lanecast::RenderOptions opt;
    opt.precision = precision_of<T>();
    opt.threads = threads;
    opt.binning = binning;
    return render_or_fail(random_100000(), vp, opt);
}

TYPED_TEST(RenderBinningThreads, EveryThreadCountGivesTheSameBits) {
    using T = TypeParam;
    const lanecast::ViewPlane vp = lanecast::scenefile::make_random_scene(1, 1).view;  // the scene's own 400×400
    const Frame one = render_with<T>(vp, 1, true);
    EXPECT_GT(hits_in(one), long(vp.hres) * vp.vres / 2) << "the scene must be visible to mean something";
    for (const int threads : {2, 3, 5}) {
        SCOPED_TRACE(std::to_string(threads) + " threads");
        EXPECT_EQ(count_differences(one, render_with<T>(vp, threads, true), "binned, 1 thread vs more"), 0);
    }
}

// Views the unbinned kernel can afford over 10^5 spheres: the whole window in 50×40 huge
// pixels (each ray meets hundreds of disks), and a view plane at z = 0 cutting through the
// scene (spheres straddling it, and behind it) — rendered after the first, so it reuses the
// order cached for the scene.
TYPED_TEST(RenderBinningThreads, EqualsUnbinnedAtAnyThreadCount) {
    using T = TypeParam;
    lanecast::ViewPlane whole;
    whole.hres = 50, whole.vres = 40, whole.pixel_size = 4, whole.zw = 100;
    lanecast::ViewPlane cut = whole;
    cut.hres = 37, cut.vres = 23, cut.pixel_size = 1.5, cut.zw = 0;
    for (const lanecast::ViewPlane& vp : {sanitized_view(whole), sanitized_view(cut)}) {
        SCOPED_TRACE("zw " + std::to_string(vp.zw));
        const Frame unbinned = render_with<T>(vp, 1, false);
        EXPECT_GT(hits_in(unbinned), long(vp.hres) * vp.vres / 2);
        for (const int threads : {1, 2, 3}) {
            SCOPED_TRACE(std::to_string(threads) + " threads");
            EXPECT_EQ(count_differences(render_with<T>(vp, threads, true), unbinned, "binned vs unbinned"), 0);
        }
    }
}

// 10^5 spheres, one per pixel centre of a 400×250 view (radius 0.3 pixel, z scattered by a
// fixed LCG): every sphere is seen at its own pixel, so a sphere the binning drops or lists in
// the wrong tile shows (in the random scene most spheres are hidden behind others).
TYPED_TEST(RenderBinningThreads, EverySphereOfAGridIsSeen) {
    using T = TypeParam;
    lanecast::ViewPlane vp;
    vp.hres = 400, vp.vres = 250;
    lanecast::SceneBuilder b;
    std::uint64_t state = 12345;
    for (int r = 0; r < vp.vres; ++r)
        for (int c = 0; c < vp.hres; ++c) {
            state = state * 6364136223846793005ull + 1442695040888963407ull;  // Knuth's MMIX LCG
            const double z = -100 + 150 * double(state >> 11) * 0x1p-53;
            b.add(lanecast::SphereDesc{{c - 0.5 * vp.hres + 0.5, r - 0.5 * vp.vres + 0.5, z}, 0.3, {1, 1, 1}});
        }
    auto scene = b.build();
    ASSERT_TRUE(scene.has_value()) << scene.error();
    for (const int threads : {1, 2, 3}) {
        SCOPED_TRACE(std::to_string(threads) + " threads");
        lanecast::RenderOptions opt;
        opt.precision = precision_of<T>();
        opt.threads = threads;
        const Frame f = render_or_fail(*scene, vp, opt);
        ASSERT_EQ(f.id.size(), std::size_t(vp.hres) * std::size_t(vp.vres));
        long wrong = 0;
        for (std::size_t i = 0; i < f.id.size(); ++i) wrong += f.id[i] != int(i);
        EXPECT_EQ(wrong, 0) << "pixels not showing their own sphere";
    }
}

// Spheres A and B on the axis, where the cached order puts A first (cz + r: 36.0000043 against
// 36.0000028, in double) but B's float key fz − r is the lower (63.99999237 against 64.0), and
// a plane between them (t = 63.99999619). B is nearest. Had A's key stayed 64.0, the tile
// kernel would stop before B as soon as the plane's t is below it; the keys are made a suffix
// minimum, so A's is B's. Found by searching float pairs (numpy, 4·10^6 draws near cz = 36).
TEST(RenderBinningOrder, KeysOutOfOrderWithTheCachedOrderStillExact) {
    const float cz_a = 35.9999885559082f, r_a = 1.5757012079120614e-05f;
    const float cz_b = 35.99998092651367f, r_b = 2.188029611716047e-05f;
    const float plane_z = 36.000003814697266f;  // 100 − 63.999996185302734, exact in float
    ASSERT_GT(double(cz_a) + double(r_a), double(cz_b) + double(r_b)) << "A must come first in the cached order";
    ASSERT_GT((100.0f - cz_a) - r_a, (100.0f - cz_b) - r_b) << "A's key must be the larger";
    auto scene = lanecast::SceneBuilder()
                     .add(lanecast::SphereDesc{{0, 0, cz_a}, r_a, {1, 0, 0}})
                     .add(lanecast::SphereDesc{{0, 0, cz_b}, r_b, {0, 1, 0}})
                     .add(lanecast::PlaneDesc{{0, 0, plane_z}, {0, 0, 1}, {0, 0, 1}})
                     .build();
    ASSERT_TRUE(scene.has_value()) << scene.error();
    lanecast::ViewPlane vp;
    vp.hres = 1, vp.vres = 1;  // the one pixel's ray runs down the axis
    lanecast::RenderOptions opt;
    opt.binning = false;
    const Frame unbinned = render_or_fail(*scene, vp, opt);
    ASSERT_EQ(unbinned.id.size(), 1u);
    EXPECT_EQ(unbinned.id[0], 1) << "B, in front of the plane";
    EXPECT_EQ(unbinned.t[0], double((100.0f - cz_b) - r_b));
    opt.binning = true;
    EXPECT_EQ(count_differences(render_or_fail(*scene, vp, opt), unbinned, "binned vs unbinned"), 0);
}

}  // namespace
}  // namespace lctest
