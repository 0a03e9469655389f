// The renderer's binned path (spheres binned into screen tiles, front to back, early exit)
// equals the unbinned one bit for bit, and both equal CoherentPacket::intersect of the same
// pixel rays (docs/design.md §10), for float and double, every ISA and both formulations.
#include "packets.hpp"
#include "render_support.hpp"

namespace lctest {
namespace {

using lanecast::Frame;
using lanecast::Scene;

template <class T>
class RenderBinning : public ::testing::Test {};
TYPED_TEST_SUITE(RenderBinning, RealTypes, RealTypeNames);

// The pixel rays of eq. 3.10 through CoherentPacket::intersect, row by row.
template <class T>
Frame via_coherent(const Scene& scene, const lanecast::ViewPlane& vp) {
    Frame f{vp.hres, vp.vres, {}, {}, {}};
    const T s = T(vp.pixel_size);
    for (int r = 0; r < vp.vres; ++r) {
        for (int c0 = 0; c0 < vp.hres; c0 += 8) {
            lanecast::CoherentPacket<T> p{};
            const int n = std::min(8, vp.hres - c0);
            for (int l = 0; l < 8; ++l) {
                p.ox[l] = s * T((c0 + l + 0.5) - 0.5 * vp.hres);
                p.oy[l] = s * T((r + 0.5) - 0.5 * vp.vres);
                p.oz[l] = T(vp.zw);
            }
            lanecast::HitPacket<T> h = garbage_hits<T>();
            EXPECT_EQ(scene.intersect(p, h, lanecast::lanes_first(n)), lanecast::Status::ok);
            for (int l = 0; l < n; ++l) f.id.push_back(h.id[l]), f.t.push_back(double(h.t[l]));
        }
    }
    return f;
}

TYPED_TEST(RenderBinning, BinnedEqualsUnbinnedEqualsCoherent) {
    using T = TypeParam;
    for_each_config([&](const Config& c) {
        for (const RenderScene& rs : render_sweep(test_seed())) {
            SCOPED_TRACE(rs.name + " seed " + std::to_string(test_seed()));
            auto scene = builder_for(rs.objects, c, rs.epsilon).build();
            ASSERT_TRUE(scene.has_value()) << scene.error();
            lanecast::RenderOptions opt;
            opt.precision = precision_of<T>();
            opt.binning = true;
            const Frame binned = render_or_fail(*scene, rs.vp, opt);
            opt.binning = false;
            const Frame unbinned = render_or_fail(*scene, rs.vp, opt);
            EXPECT_EQ(count_differences(binned, unbinned, "binned vs unbinned"), 0);
            EXPECT_EQ(count_differences(binned, via_coherent<T>(*scene, rs.vp), "render vs CoherentPacket"), 0);
            long hits = 0;
            for (const int id : binned.id) hits += id >= 0;
            if (rs.vp.hres * rs.vp.vres > 1) {
                EXPECT_GT(hits, 0) << "the scene must be visible to mean something";
            }
        }
    });
}

// Spheres straddling the view plane (zw inside the sphere: the ray starts inside and hits the
// far side), behind it (never hit), and partly or wholly outside the window.
TYPED_TEST(RenderBinning, StraddlingBehindAndOutside) {
    using T = TypeParam;
    lanecast::ViewPlane vp;
    vp.hres = 41, vp.vres = 29;
    const std::vector<ObjectDesc> objects = {
        sphere({0, 0, 100}, 10),      // straddles zw = 100: every disk pixel sees its far side
        sphere({0, 0, 120}, 5),       // behind the view plane: invisible
        sphere({20, 0, 0}, 6),        // partly outside the right edge
        sphere({-400, 300, 0}, 50),   // wholly outside
        sphere({-8, -14, 50}, 4),     // partly outside the bottom edge
        sphere({-15, 8, 106}, 6),     // touches zw from behind at pixel (22, 5): its ray starts on
                                      // the surface pointing out, so the sphere is invisible
    };
    for_each_render<T>(objects, vp, [&](const Frame& f, const Scene&, const Config&) {
        for (int r = 0; r < vp.vres; ++r)
            for (int col = 0; col < vp.hres; ++col) {
                const std::size_t i = std::size_t(r * vp.hres + col);
                const double x = col - 0.5 * vp.hres + 0.5, y = r - 0.5 * vp.vres + 0.5;
                EXPECT_NE(f.id[i], 1) << "behind the view plane, pixel " << r << "," << col;
                EXPECT_NE(f.id[i], 3) << "outside the window, pixel " << r << "," << col;
                EXPECT_NE(f.id[i], 5) << "touching the view plane from behind, pixel " << r << "," << col;
                if (x * x + y * y < 99) {  // inside sphere 0's disk (away from its rim)
                    EXPECT_EQ(f.id[i], 0) << r << "," << col;
                    EXPECT_NEAR(f.t[i], std::sqrt(100 - x * x - y * y), 1e-4) << "far side, pixel " << r << "," << col;
                }
            }
    });
}

// Exact ties in a render: duplicate spheres (the lower id wins everywhere), and two spheres
// with the same front-to-back bound fz − r that tie on the axis (the early exit must not skip
// a sphere whose bound equals the best t).
TYPED_TEST(RenderBinning, TiesGoToTheLowerId) {
    using T = TypeParam;
    lanecast::ViewPlane vp;
    vp.hres = 33, vp.vres = 27;  // odd: a pixel centre lies on the axis
    const std::vector<ObjectDesc> objects = {sphere({40, 40, 0}, 3), sphere({-6, 5, 5}, 4), sphere({0, 0, 0}, 10),
                                             sphere({-6, 5, 5}, 4), sphere({0, 0, -5}, 15), plane({0, 0, -30}, {0, 0, 1})};
    for_each_render<T>(objects, vp, [&](const Frame& f, const Scene&, const Config&) {
        const std::size_t axis = std::size_t(13 * vp.hres + 16);
        EXPECT_EQ(f.id[axis], 2) << "spheres 2 and 4 tie at t = 90 on the axis";
        EXPECT_EQ(f.t[axis], 90.0);
        EXPECT_EQ(f.id[std::size_t((13 + 5) * vp.hres + 16 - 6)], 1) << "the duplicates are in front at (-6, 5)";
        for (const int id : f.id) EXPECT_NE(id, 3) << "the duplicate of sphere 1 never wins";
    });
}

// Spheres so far outside the window that their pixel rectangles lie beyond the range of int
// (> 2^31 pixels away), left, right, above and below; plus one visible sphere.
TYPED_TEST(RenderBinning, FarOutsideWindow) {
    using T = TypeParam;
    lanecast::ViewPlane vp;
    vp.hres = 37, vp.vres = 23;
    const std::vector<ObjectDesc> objects = {sphere({3e9, 0, 0}, 1), sphere({-3e9, 0, 0}, 1), sphere({0, 3e9, 0}, 1),
                                             sphere({0, -3e9, 0}, 1), sphere({0, 0, 0}, 5)};
    for_each_config([&](const Config& c) {
        auto scene = builder_for(objects, c).build();
        ASSERT_TRUE(scene.has_value()) << scene.error();
        lanecast::RenderOptions opt;
        opt.precision = precision_of<T>();
        opt.binning = false;
        const Frame unbinned = render_or_fail(*scene, vp, opt);
        opt.binning = true;
        const Frame binned = render_or_fail(*scene, vp, opt);
        EXPECT_EQ(count_differences(binned, unbinned, "binned vs unbinned"), 0);
        for (const int id : binned.id) EXPECT_TRUE(id == -1 || id == 4) << id;
    });
}

}  // namespace
}  // namespace lctest
