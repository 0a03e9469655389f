#include "concurrency_support.hpp"

#include <cstring>
#include <latch>
#include <limits>
#include <random>
#include <string>
#include <thread>

namespace lanecast::concurrency {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
    return lo + (hi - lo) * double(rng() >> 11) * 0x1p-53;
}

template <class T>
RayPacket<T> packet_of(std::span<const Ray<T>> rays, std::size_t first) {
    RayPacket<T> p{};
    for (std::size_t l = 0; l < 8 && first + l < rays.size(); ++l) {
        const Ray<T>& r = rays[first + l];
        p.ox[l] = r.ox, p.oy[l] = r.oy, p.oz[l] = r.oz, p.dx[l] = r.dx, p.dy[l] = r.dy, p.dz[l] = r.dz;
    }
    return p;
}

/// Ray i's interval in the interval queries: a window that cuts some hits off on both sides.
template <class T>
Interval<T> interval_of(std::size_t i) {
    return {T(0.25 * double(i % 5)), T(4.0 + 3.0 * double(i % 11))};
}

template <class T>
void append(Answers<T>& a, const HitPacket<T>& h, const HitGeometry<T>* g) {
    a.t.insert(a.t.end(), h.t, h.t + 8);
    a.id.insert(a.id.end(), h.id, h.id + 8);
    if (g != nullptr)
        for (const T* f : {g->px, g->py, g->pz, g->nx, g->ny, g->nz}) a.t.insert(a.t.end(), f, f + 8);
}

template <class T>
void packets(const Scene& scene, std::span<const Ray<T>> rays, Answers<T>& a) {
    for (std::size_t i = 0; i < rays.size(); i += 8) {
        const RayPacket<T> p = packet_of(rays, i);
        const LaneMask mask = (i / 8) % 3 == 0 ? LaneMask(0x5A) : lanes_first(int(rays.size() - i));
        HitPacket<T> h{};
        HitGeometry<T> g{};
        a.status.push_back(int(scene.intersect(p, h, mask, &g)));
        append(a, h, &g);
        CoherentPacket<T> c{};
        std::memcpy(c.ox, p.ox, sizeof c.ox), std::memcpy(c.oy, p.oy, sizeof c.oy), std::memcpy(c.oz, p.oz, sizeof c.oz);
        c.dx = p.dx[0], c.dy = p.dy[0], c.dz = p.dz[0];
        a.status.push_back(int(scene.intersect(c, h, mask)));
        append<T>(a, h, nullptr);
        IntervalPacket<T> iv{};
        for (std::size_t l = 0; l < 8; ++l) iv.tmin[l] = interval_of<T>(i + l).tmin, iv.tmax[l] = interval_of<T>(i + l).tmax;
        a.status.push_back(int(scene.intersect(p, iv, h, mask)));
        append<T>(a, h, nullptr);
        LaneMask occ = 0, occ_iv = 0;
        a.status.push_back(int(scene.occluded(p, occ, mask)));
        a.status.push_back(int(scene.occluded(p, iv, occ_iv, mask)));
        a.occ.push_back(occ), a.occ.push_back(occ_iv);
    }
}

template <class T>
void streams(const Scene& scene, std::span<const Ray<T>> rays, Answers<T>& a) {
    const std::size_t n = rays.size();
    std::vector<Hit<T>> hits(n);
    std::vector<Interval<T>> iv(n);
    for (std::size_t i = 0; i < n; ++i) iv[i] = interval_of<T>(i);
    auto take = [&] {
        for (const Hit<T>& h : hits) a.t.push_back(h.t), a.id.push_back(h.id);
    };
    a.status.push_back(int(scene.intersect(rays, std::span<Hit<T>>(hits))));
    take();
    a.status.push_back(int(scene.intersect(rays, std::span<const Interval<T>>(iv), std::span<Hit<T>>(hits))));
    take();
    // In place from flat rows ox,oy,oz,dx,dy,dz and separate interval arrays.
    std::vector<T> rows(6 * n), tmin(n), tmax(n), t(n);
    std::vector<std::int32_t> id(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Ray<T>& r = rays[i];
        const T row[6] = {r.ox, r.oy, r.oz, r.dx, r.dy, r.dz};
        std::memcpy(&rows[6 * i], row, sizeof row);
        tmin[i] = iv[i].tmin, tmax[i] = iv[i].tmax;
    }
    const RayStream<T> plain{rows.data(), rows.data() + 3, n, 6, nullptr, nullptr, 1};
    const RayStream<T> windowed{rows.data(), rows.data() + 3, n, 6, tmin.data(), tmax.data(), 1};
    for (const RayStream<T>* s : {&plain, &windowed}) {
        a.status.push_back(int(scene.intersect(*s, HitStream<T>{t.data(), id.data(), 1, 1})));
        a.t.insert(a.t.end(), t.begin(), t.end()), a.id.insert(a.id.end(), id.begin(), id.end());
    }
    std::vector<std::uint8_t> occ(n);
    a.status.push_back(int(scene.occluded(rays, std::span<std::uint8_t>(occ))));
    a.occ.insert(a.occ.end(), occ.begin(), occ.end());
    a.status.push_back(int(scene.occluded(rays, std::span<const Interval<T>>(iv), std::span<std::uint8_t>(occ))));
    a.occ.insert(a.occ.end(), occ.begin(), occ.end());
    for (const RayStream<T>* s : {&plain, &windowed}) {
        a.status.push_back(int(scene.occluded(*s, occ.data())));
        a.occ.insert(a.occ.end(), occ.begin(), occ.end());
    }
}

template <class V>
::testing::AssertionResult same_array(const char* what, const V& e, const V& a) {
    if (e.size() != a.size())
        return ::testing::AssertionFailure() << what << ": " << a.size() << " entries, expected " << e.size();
    using E = typename V::value_type;
    for (std::size_t i = 0; i < e.size(); ++i)
        if (std::memcmp(&e[i], &a[i], sizeof(E)) != 0)
            return ::testing::AssertionFailure() << what << "[" << i << "] = " << a[i] << ", single-threaded run gave " << e[i];
    return ::testing::AssertionSuccess();
}

}  // namespace

SceneBuilder random_builder(std::uint64_t seed, int spheres, Accel accel) {
    std::mt19937_64 rng(seed);
    SceneBuilder b;
    b.accel(accel);
    for (int i = 0; i < spheres; ++i) {
        const Color c{float(uniform(rng, 0, 1)), float(uniform(rng, 0, 1)), float(uniform(rng, 0, 1))};
        b.add(SphereDesc{{uniform(rng, -20, 20), uniform(rng, -20, 20), uniform(rng, -20, 20)}, uniform(rng, 0.2, 3), c});
    }
    b.add(PlaneDesc{{0, -25, 0}, {0, 1, 0.1}, {0.5f, 0.5f, 0.5f}});
    b.add(PlaneDesc{{0, 0, -40}, {0.2, 0, 1}, {0.2f, 0.3f, 0.4f}});
    return b;
}

template <class T>
std::vector<Ray<T>> random_rays(std::uint64_t seed, std::size_t n) {
    std::mt19937_64 rng(seed);
    std::vector<Ray<T>> rays(n);
    for (std::size_t i = 0; i < n; ++i) {
        Ray<T>& r = rays[i];
        r.ox = T(uniform(rng, -30, 30)), r.oy = T(uniform(rng, -30, 30)), r.oz = T(uniform(rng, -30, 30));
        r.dx = T(uniform(rng, -10, 10) - double(r.ox)), r.dy = T(uniform(rng, -10, 10) - double(r.oy));
        r.dz = T(uniform(rng, -10, 10) - double(r.oz));
        switch (i % 16) {  // a few axis-aligned, subnormal and huge components
            case 3: r.dx = 0; break;
            case 7: r.dy = std::numeric_limits<T>::denorm_min(); break;
            case 11: r.dz = T(1e30); break;
            default: break;
        }
    }
    return rays;
}

template <class T>
Answers<T> query_all(const Scene& scene, std::span<const Ray<T>> rays) {
    Answers<T> a;
    packets(scene, rays, a);
    streams(scene, rays, a);
    return a;
}

template <class T>
::testing::AssertionResult same_bits(const Answers<T>& e, const Answers<T>& a) {
    for (auto r : {same_array("status", e.status, a.status), same_array("t", e.t, a.t), same_array("id", e.id, a.id)})
        if (!r) return r;
    std::vector<int> eo(e.occ.begin(), e.occ.end()), ao(a.occ.begin(), a.occ.end());
    return same_array("occluded", eo, ao);
}

void run_together(int n, const std::function<void(int)>& body) {
    std::latch start(n);
    std::vector<std::thread> threads;
    threads.reserve(std::size_t(n));
    for (int i = 0; i < n; ++i)
        threads.emplace_back([&, i] {
            start.arrive_and_wait();
            body(i);
        });
    for (std::thread& t : threads) t.join();
}

template std::vector<Ray<float>> random_rays<float>(std::uint64_t, std::size_t);
template std::vector<Ray<double>> random_rays<double>(std::uint64_t, std::size_t);
template Answers<float> query_all<float>(const Scene&, std::span<const Ray<float>>);
template Answers<double> query_all<double>(const Scene&, std::span<const Ray<double>>);
template ::testing::AssertionResult same_bits<float>(const Answers<float>&, const Answers<float>&);
template ::testing::AssertionResult same_bits<double>(const Answers<double>&, const Answers<double>&);

}  // namespace lanecast::concurrency
