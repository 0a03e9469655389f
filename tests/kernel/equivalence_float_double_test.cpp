// The float kernel against the double reference computed from the same float inputs
// (docs/design.md §7): identical ids outside the ambiguity bands, t within a relative bound.
#include "packets.hpp"
#include "sweep.hpp"
#include "tally.hpp"

#include <bound_report.hpp>


namespace lctest {
namespace {

using lanecast::Hit;
using lanecast::Ray;
using lanecast::Scene;
using lanecast::Vec3;

constexpr int kPrecisionPackets = 300;

// Relative t error of the float kernel outside the bands. Its size is set by the band edge:
// an origin at relative distance 1e-4 from a surface has t ≈ c/(2r) with c = f·f − r² carrying
// ~u·r² of float rounding, a relative error up to ~u/1e-4 ≈ 6e-4 (u = 2^-24).
// Measured (default seed, 36,000 rays per entry point): max 5.9e-4, p99.9 ≤ 2.4e-5 [seeds
// 1..30: max 7.9e-4, p99.9 ≤ 4.2e-5]. Spheres only, the scale-normalized error |Δt|·|d|/(u·S),
// S = |o| + |c| + r (docs/design.md §8): stable max 9.4 [60], textbook max 151 [231] — the textbook
// formula's b² − 4ac loses more. Every entry point shares these bounds, set by the entry point
// with the largest 30-seed maximum (relative: ortho 7.9e-4, 2.5× under the bound; normalized:
// packet and stream 60 and 231, 2.1× and 2.2×); the others (packet relative 3.4e-4, ortho
// normalized 11.6 and 41) sit 6–12× under them — the same float inputs through solves whose
// tails the sweep samples more or less deeply, not a looser contract for some entry points.
constexpr Bounds kRelative{lanecast::bounds::kFloatVsDoubleRelative.max, lanecast::bounds::kFloatVsDoubleRelative.p999};
using lanecast::bounds::kMaxNormalizedStable;
using lanecast::bounds::kMaxNormalizedTextbook;

enum class Entry { packet, coherent, ortho, stream };
const char* name(Entry e) {
    switch (e) {
        case Entry::packet: return "packet";
        case Entry::coherent: return "coherent";
        case Entry::ortho: return "ortho";
        case Entry::stream: return "stream";
    }
    return "?";
}

// 8 rays for entry `e`: general rays, or origins sharing one direction.
void make_rays(Entry e, Rng& rng, const Scene& scene, Ray<float>* rays) {
    if (e == Entry::packet || e == Entry::stream) {
        for (int l = 0; l < 8; ++l) rays[l] = to_real<float>(random_ray(rng, scene));
        return;
    }
    Vec3 d{0, 0, -1};
    if (e == Entry::coherent) {
        const Vec3 u = rng.unit_vector();
        const double len = rng.log_uniform(0.1, 10);
        d = {u.x * len, u.y * len, u.z * len};
    }
    for (int l = 0; l < 8; ++l) {
        const Vec3 o = random_origin(rng, scene, d);
        rays[l] = to_real<float>(lanecast::Ray<double>{o.x, o.y, o.z, d.x, d.y, d.z});
    }
}

std::vector<Hit<float>> cast(Entry e, const Scene& scene, const Ray<float>* rays) {
    if (e == Entry::stream) return via_stream<float>(scene, std::span<const Ray<float>>(rays, 8));
    lanecast::HitPacket<float> h = garbage_hits<float>();
    const auto s = e == Entry::packet ? scene.intersect(pack(rays), h)
                                      : scene.intersect(pack_coherent(rays, rays[0].dx, rays[0].dy, rays[0].dz), h);
    EXPECT_EQ(s, lanecast::Status::ok);
    std::vector<Hit<float>> out;
    for (int l = 0; l < 8; ++l) out.push_back(lane(h, l));
    return out;
}

TEST(EquivalenceFloatDouble, FloatKernelMatchesDoubleReference) {
    for_each_config([&](const Config& c) {
        for (const Entry e : {Entry::packet, Entry::coherent, Entry::ortho, Entry::stream}) {
            SCOPED_TRACE(name(e));
            Tally tally;
            for_each_sweep_scene(c, [&](const Scene& scene, Rng& rng) {
                const Oracle<float> oracle(scene, c.quadratic);
                for (int k = 0; k < kPrecisionPackets; ++k) {
                    Ray<float> rays[8];
                    make_rays(e, rng, scene, rays);
                    const std::vector<Hit<float>> got = cast(e, scene, rays);
                    for (int l = 0; l < 8; ++l)
                        check_against_double(tally, oracle, rays[l], got[std::size_t(l)],
                                             "packet " + std::to_string(k) + " lane " + std::to_string(l));
                }
            });
            const bool stable = c.quadratic == lanecast::Quadratic::stable;
            // The orthographic entry's fixed direction: up to 10 % excluded, as equivalence_coherent_test.cpp.
            const Bounds b = e == Entry::ortho ? Bounds{kRelative.max, kRelative.p999, 0.1} : kRelative;
            expect_within(tally, b, std::string("float vs double ") + name(e) + " " + describe(c));
            const double normalized_bound = stable ? kMaxNormalizedStable : kMaxNormalizedTextbook;
            lanecast::bounds::report_bound(std::string("float vs double normalized ") + name(e) + " " + describe(c),
                                           tally.max_normalized, normalized_bound);
            EXPECT_LE(tally.max_normalized, normalized_bound);
        }
    });
}

}  // namespace
}  // namespace lctest
