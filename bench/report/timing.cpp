#include "timing.hpp"

#include <numerics/sampling.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

namespace report {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kSpheres = 256;
constexpr int kGrid = 32;
constexpr int kRays = kGrid * kGrid;

lanecast::Scene timing_scene(const Variant& v, lanecast::Isa isa) {
    numerics::Rng rng(0x5eedULL);
    lanecast::SceneBuilder b;
    for (int i = 0; i < kSpheres; ++i) b.add(lanecast::SphereDesc{rng.in_cube(10), rng.uniform(0.2, 1.0)});
    return b.quadratic(v.q).isa(isa).build().value();
}

// Runs all packets `passes` times; the id sum keeps the work observable.
template <class Packet, class T>
std::int64_t run(const lanecast::Scene& s, const std::vector<Packet>& packets, int passes) {
    std::int64_t sum = 0;
    lanecast::HitPacket<T> h;
    for (int p = 0; p < passes; ++p)
        for (const Packet& pk : packets) {
            if (s.intersect(pk, h) == lanecast::Status::ok) sum += h.id[0] + h.id[7];
        }
    return sum;
}

template <class Packet, class T>
double median_ns(const lanecast::Scene& s, const std::vector<Packet>& packets, int repetitions) {
    volatile std::int64_t sink = run<Packet, T>(s, packets, 1);  // warm up
    const auto t0 = Clock::now();
    sink = sink + run<Packet, T>(s, packets, 1);
    const double once = std::chrono::duration<double>(Clock::now() - t0).count();
    const int passes = std::max(1, int(0.02 / std::max(once, 1e-9)));
    std::vector<double> samples;
    for (int r = 0; r < repetitions; ++r) {
        const auto a = Clock::now();
        sink = sink + run<Packet, T>(s, packets, passes);
        samples.push_back(std::chrono::duration<double, std::nano>(Clock::now() - a).count() /
                          (double(passes) * kRays * kSpheres));
    }
    std::nth_element(samples.begin(), samples.begin() + std::ptrdiff_t(samples.size() / 2), samples.end());
    return samples[samples.size() / 2];
}

template <class T>
double measure(const Variant& v, lanecast::Isa isa, int repetitions) {
    const lanecast::Scene scene = timing_scene(v, isa);
    numerics::Rng rng(0xface5eedULL);
    if (v.ortho) {
        std::vector<lanecast::CoherentPacket<T>> packets(kRays / 8);
        for (int i = 0; i < kRays; ++i) {
            auto& p = packets[std::size_t(i / 8)];
            p.ox[i % 8] = T(-10 + 20.0 * (i % kGrid + 0.5) / kGrid);
            p.oy[i % 8] = T(-10 + 20.0 * (i / kGrid + 0.5) / kGrid);
            p.oz[i % 8] = T(100);
        }
        return median_ns<lanecast::CoherentPacket<T>, T>(scene, packets, repetitions);
    }
    std::vector<lanecast::RayPacket<T>> packets(kRays / 8);
    for (int i = 0; i < kRays; ++i) {
        const lanecast::Vec3 d = rng.direction(), o = numerics::sub(rng.in_cube(10), numerics::scale(30, d));
        auto& p = packets[std::size_t(i / 8)];
        const int l = i % 8;
        p.ox[l] = T(o.x), p.oy[l] = T(o.y), p.oz[l] = T(o.z), p.dx[l] = T(d.x), p.dy[l] = T(d.y), p.dz[l] = T(d.z);
    }
    return median_ns<lanecast::RayPacket<T>, T>(scene, packets, repetitions);
}

}  // namespace

double ns_per_test(const Variant& v, lanecast::Isa isa, int repetitions) {
    return v.is_float ? measure<float>(v, isa, repetitions) : measure<double>(v, isa, repetitions);
}

}  // namespace report
