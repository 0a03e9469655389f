// Volume where the claims are made (docs/design.md §10): on the random scenes of 10^4 and 10^5 spheres
// (the built-in random-N generator) the full 400×400 render is bitwise the same binned and
// unbinned and on every ISA, float and double; general RayPacket rays with NaN lanes are
// bitwise the same on every ISA; and the 10^6-sphere scene is bitwise the same binned,
// unbinned and on every ISA over a full row of tiles (400 × 16 pixels). Labelled `heavy`:
// ~1 min in Release, too slow under the sanitizers (the asan test preset excludes the label).
#include <lanecast/lanecast.hpp>
#include <lanecast/scenefile/random_scene.hpp>
#include <lanecast/scenefile/scene_file.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace lanecast;

// Number of pixels whose id or t bits differ; the first few are reported.
long differences(const Frame& a, const Frame& b, const std::string& what) {
    EXPECT_EQ(a.id.size(), b.id.size()) << what;
    long n = 0;
    for (std::size_t i = 0; i < std::min(a.id.size(), b.id.size()); ++i)
        if ((a.id[i] != b.id[i] || std::memcmp(&a.t[i], &b.t[i], sizeof(double)) != 0) && ++n <= 5)
            ADD_FAILURE() << what << ": pixel " << i << ": id " << a.id[i] << " t " << a.t[i] << " vs id " << b.id[i]
                          << " t " << b.t[i];
    return n;
}

Frame render_or_fail(const Scene& scene, const ViewPlane& vp, Precision p, bool binning) {
    RenderOptions opt;
    opt.precision = p;
    opt.binning = binning;
    auto f = render(scene, vp, opt);
    EXPECT_TRUE(f.has_value()) << f.error();
    return f ? std::move(f).value() : Frame{};
}

Scene build(const scenefile::SceneDescription& d, Isa isa) {
    auto s = scenefile::build_scene(d, Precisions::both, Quadratic::stable, isa);
    EXPECT_TRUE(s.has_value()) << s.error();
    return std::move(s).value();
}

// Binned on every ISA equals binned on the first; unbinned (first ISA) equals binned.
void expect_bitwise_everywhere(const scenefile::SceneDescription& d, const ViewPlane& vp, const std::string& name) {
    const std::vector<Isa> isas = supported_isas();
    for (const Precision p : {Precision::f32, Precision::f64}) {
        const std::string what = name + (p == Precision::f32 ? " float" : " double");
        const Scene first = build(d, isas.front());
        const Frame binned = render_or_fail(first, vp, p, true);
        long hits = 0;
        for (const int id : binned.id) hits += id >= 0;
        EXPECT_GT(hits, long(binned.id.size() / 20)) << what << ": the view must see the scene";
        EXPECT_EQ(differences(binned, render_or_fail(first, vp, p, false), what + " binned vs unbinned"), 0);
        for (std::size_t k = 1; k < isas.size(); ++k)
            EXPECT_EQ(differences(binned, render_or_fail(build(d, isas[k]), vp, p, true),
                                  what + " " + to_string(isas.front()) + " vs " + to_string(isas[k])),
                      0);
    }
}

TEST(Volume, RandomScenesFullRenderBitwiseBinnedUnbinnedAndIsas) {
    for (const std::size_t n : {10000u, 100000u}) {
        const scenefile::SceneDescription d = scenefile::make_random_scene(n, n);
        ASSERT_EQ(d.view.hres, 400);
        ASSERT_EQ(d.view.vres, 400);
        expect_bitwise_everywhere(d, d.view, "random-" + std::to_string(n));
    }
}

TEST(Volume, OneMillionSpheresFullRowOfTilesBitwise) {
    const scenefile::SceneDescription d = scenefile::make_random_scene(1'000'000, 7);
    ViewPlane vp = d.view;
    vp.vres = 16;  // one row of 8 × 16 tiles across the whole width
    expect_bitwise_everywhere(d, vp, "random-1000000 row of tiles");
}

// 4096 general rays through the scene's box, a NaN origin in lanes 3 and 6 of every packet:
// NaN lanes miss, every other lane is bitwise the same on every ISA.
template <class T>
void rays_with_nan_lanes_agree(const scenefile::SceneDescription& d) {
    const std::vector<Isa> isas = supported_isas();
    scenefile::SplitMix64 rng{d.object_count};
    std::vector<RayPacket<T>> packets(512);
    for (RayPacket<T>& p : packets)
        for (int l = 0; l < 8; ++l) {
            p.ox[l] = T(rng.uniform(-150, 150)), p.oy[l] = T(rng.uniform(-150, 150)), p.oz[l] = T(200);
            p.dx[l] = T(rng.uniform(-0.5, 0.5)), p.dy[l] = T(rng.uniform(-0.5, 0.5)), p.dz[l] = T(-1);
            if (l == 3 || l == 6) p.ox[l] = std::numeric_limits<T>::quiet_NaN();
        }
    std::vector<HitPacket<T>> first(packets.size());
    long hits = 0;
    for (std::size_t k = 0; k < isas.size(); ++k) {
        const Scene scene = build(d, isas[k]);
        long wrong = 0;
        for (std::size_t i = 0; i < packets.size(); ++i) {
            HitPacket<T> h{};
            ASSERT_EQ(scene.intersect(packets[i], h), Status::ok);
            for (int l = 0; l < 8; ++l) {
                if (l == 3 || l == 6) {
                    EXPECT_EQ(h.id[l], -1) << "NaN lane";
                    EXPECT_EQ(h.t[l], std::numeric_limits<T>::infinity()) << "NaN lane";
                }
                if (k == 0) {
                    hits += h.id[l] >= 0;
                    continue;
                }
                if ((h.id[l] != first[i].id[l] || std::memcmp(&h.t[l], &first[i].t[l], sizeof(T)) != 0) && ++wrong <= 5)
                    ADD_FAILURE() << to_string(isas[k]) << " packet " << i << " lane " << l << ": id " << h.id[l]
                                  << " vs " << first[i].id[l];
            }
            if (k == 0) first[i] = h;
        }
        EXPECT_EQ(wrong, 0) << to_string(isas[k]);
    }
    EXPECT_GT(hits, 1000) << "the rays must hit to mean something";
}

TEST(Volume, HundredThousandSpheresNanLanesBitwiseOnEveryIsa) {
    const scenefile::SceneDescription d = scenefile::make_random_scene(100000, 100000);
    rays_with_nan_lanes_agree<float>(d);
    rays_with_nan_lanes_agree<double>(d);
}

}  // namespace
