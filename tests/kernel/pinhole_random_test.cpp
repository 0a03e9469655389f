// Randomized pinhole views (seeded: LANECAST_TEST_SEED; the seed and scene index are printed on
// failure) of random spheres and planes, on every ISA this CPU runs, float and double: the binned
// and unbinned pinhole renders equal the general packet path on pinhole_ray's rays, ids and t bit
// for bit. The scenes put spheres around the eye, straddling its plane and behind it, tiny and
// far, huge and near, so the projected-sphere binning meets every case it must handle.
#include "pinhole_support.hpp"
#include "render_support.hpp"
#include "sanitized.hpp"
#include "rng.hpp"
#include "test_config.hpp"

#include <gtest/gtest.h>

namespace lctest {
namespace {

struct View {
    lanecast::ViewPlane vp;
    lanecast::PinholeCamera cam;
    lanecast::SceneBuilder builder;
};

View random_view(Rng& rng, int spheres) {
    View v;
    v.vp.hres = 1 + rng.below(120), v.vp.vres = 1 + rng.below(90);
    const lanecast::Vec3 e = rng.in_cube(60), dir = rng.unit_vector(), up = rng.unit_vector();
    const double reach = rng.log_uniform(1, 500);
    v.cam = {e, {e.x + reach * dir.x, e.y + reach * dir.y, e.z + reach * dir.z}, up, rng.log_uniform(1, 1000),
             rng.log_uniform(0.25, 8)};
    // A field of view from ~20° to ~130° across: half-width / d = tan of half the angle.
    v.vp.pixel_size = v.cam.distance * v.cam.zoom * rng.log_uniform(0.2, 2) / (0.5 * v.vp.hres);
    for (int i = 0; i < spheres; ++i) {
        lanecast::SphereDesc s;
        if (rng.chance(0.05)) {  // around the eye: containing it, or just beside it
            const lanecast::Vec3 o = rng.in_cube(2);
            s.center = {e.x + o.x, e.y + o.y, e.z + o.z}, s.radius = rng.log_uniform(0.5, 6);
        } else {
            s.center = rng.in_cube(120), s.radius = rng.log_uniform(0.02, 40);
        }
        s.color = {float(rng.unit()), float(rng.unit()), 0.5f};
        v.builder.add(s);
    }
    if (rng.chance(0.3)) v.builder.add(lanecast::PlaneDesc{rng.in_cube(50), rng.unit_vector(), {0, 1, 0}});
    return v;
}

TEST(PinholeRandom, BinnedAndUnbinnedEqualThePacketPath) {
    const std::uint64_t seed = test_seed();
    const int counts[] = {1, 7, 9, 17, 200, 2000};
    for (lanecast::Isa isa : lanecast::supported_isas())
        for (int k = 0; k < sanitized_count(24, 2); ++k) {
            Rng rng(seed + std::uint64_t(k));
            View v = random_view(rng, counts[k % 6]);
            auto scene = v.builder.isa(isa).build();
            ASSERT_TRUE(scene.has_value()) << scene.error();
            ASSERT_EQ(lanecast::check_camera({lanecast::Projection::pinhole, v.cam}), "") << "seed " << seed << " scene " << k;
            for (auto p : {lanecast::Precision::f32, lanecast::Precision::f64}) {
                const lanecast::Frame want = p == lanecast::Precision::f32 ? packet_path_frame<float>(*scene, v.vp, v.cam)
                                                                          : packet_path_frame<double>(*scene, v.vp, v.cam);
                for (bool binning : {true, false}) {
                    lanecast::RenderOptions opt;
                    opt.precision = p, opt.binning = binning, opt.threads = 1 + k % 2;
                    opt.camera = {lanecast::Projection::pinhole, v.cam};
                    const std::string what = "seed " + std::to_string(seed) + " scene " + std::to_string(k) + " isa " +
                                             lanecast::to_string(isa) + (p == lanecast::Precision::f32 ? " float" : " double") +
                                             (binning ? " binned" : " unbinned");
                    EXPECT_EQ(count_differences(render_or_fail(*scene, v.vp, opt), want, what), 0) << what;
                }
            }
        }
}

}  // namespace
}  // namespace lctest
