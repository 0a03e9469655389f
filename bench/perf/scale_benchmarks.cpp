// scale/<n>/<pinhole|incoherent|pinhole-shuffled>/<packet|stream>/<engine>/<precision>, occluded/<n>/<packet|stream>/
// <engine>/float (n = 10^3 … 10^6; 10^7 too with LANECAST_BENCH_HUGE=1, without brute force), crossover/<n>/... and
// build/<n>/<kernel|embree> (docs/design.md §9, §12). Engines: kernel (the BVH
// the scene builds), kernel_bruteforce (Accel::none; on n >= 10^5 a 1/16 subset of the rays, so
// that a pass stays short — rays/s is per ray either way), embree. Every row is checked before
// timing: the BVH against brute force bit for bit, Embree against the kernel within float's
// ambiguity (id equal, or t within 1e-4 relative: ties and tangents).
#include "alloc_meter.hpp"
#include "bench_util.hpp"
#include "benchmarks.hpp"
#include "embree_engine.hpp"
#include "embree_scale.hpp"
#include "scale_workload.hpp"
#include "visit_counts.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace lanecast::bench {

namespace {

// `bvh` is built with Accel::bvh, which is what Accel::automatic builds at every n of the scale
// rows; the crossover rows time it below the crossover too.
struct Fixture {
    std::vector<SphereDesc> spheres;
    std::unique_ptr<Scene> bvh, brute;
    std::unique_ptr<EmbreeSpheres> embree;
};

// Scenes are built on first use (a filtered run never builds 10^6-sphere scenes it does not time).
Fixture& fixture(std::size_t n) {
    static std::map<std::size_t, Fixture> cache;
    Fixture& f = cache[n];
    if (f.spheres.empty()) {
        f.spheres = scale_spheres(n);
        f.bvh = std::make_unique<Scene>(*scale_builder(f.spheres, Accel::bvh).build());
        f.brute = std::make_unique<Scene>(*scale_builder(f.spheres, Accel::none).build());
        if (embree_available()) f.embree = make_embree_spheres(f.spheres, float(f.bvh->epsilon()));
    }
    return f;
}

template <class V>
V subset(const V& v, std::size_t n) {
    return n >= 100000 ? V(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 16)) : v;
}

// Kernel hits against reference hits: exact (`exact`) or within float's ambiguity.
template <class T>
std::string compare(const T* t_a, const std::int32_t* id_a, const T* t_b, const std::int32_t* id_b, std::size_t n,
                    bool exact) {
    std::size_t bad = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const bool close = t_a[i] == t_b[i] || std::fabs(double(t_a[i]) - double(t_b[i])) <= 1e-4 * std::fabs(double(t_b[i]));
        const bool same = id_a[i] == id_b[i] && (exact ? std::memcmp(&t_a[i], &t_b[i], sizeof(T)) == 0 : close);
        const bool tie = !exact && close;
        if (!same && !tie) ++bad;
    }
    if (bad == 0) return "";
    return std::to_string(bad) + " of " + std::to_string(n) + (exact ? " rays differ from brute force" : " rays differ from the kernel");
}

// The BVH's visits per ray on a kernel row's own rays (visit_counts.hpp), as counters: nodes
// and leaves entered per ray, and, where rays share them, node tests and leaf solves per ray.
void set_visit_counters(benchmark::State& state, const RayVisits& v, bool shared) {
    state.counters["nodes_per_ray"] = v.nodes;
    state.counters["leaves_per_ray"] = v.leaves;
    if (shared) state.counters["node_tests_per_ray"] = v.node_tests, state.counters["leaf_solves_per_ray"] = v.leaf_solves;
}

template <class T>
void packet_row(const std::string& name, std::size_t n, const std::string& engine) {
    add(name, [name, n, engine](benchmark::State& state) {
        Fixture& f = fixture(n);
        const auto pf = engine == "kernel_bruteforce" ? subset(pinhole_packets(), n) : pinhole_packets();
        std::vector<RayPacket<T>> rays;
        if constexpr (sizeof(T) == 4) rays = pf; else rays = widen(pf);
        std::vector<HitPacket<T>> hits(rays.size());
        auto run = [&](const Scene& s) { for (std::size_t k = 0; k < rays.size(); ++k) (void)s.intersect(rays[k], hits[k]); };
        const std::string err = check_once(name, [&] {
            const std::size_t m = std::min<std::size_t>(rays.size(), 64);
            std::vector<HitPacket<T>> a(m), b(m);
            for (std::size_t k = 0; k < m; ++k) (void)f.bvh->intersect(rays[k], a[k]), (void)f.brute->intersect(rays[k], b[k]);
            std::string e;
            for (std::size_t k = 0; k < m && e.empty(); ++k) e = compare(a[k].t, a[k].id, b[k].t, b[k].id, 8, true);
            if (e.empty() && engine == "embree") {
                std::vector<HitPacket<float>> x(pf.size()), y(pf.size());
                f.embree->intersect8(pf, x, true);
                for (std::size_t k = 0; k < pf.size(); ++k) (void)f.bvh->intersect(pf[k], y[k]);
                for (std::size_t k = 0; k < pf.size() && e.empty(); ++k) e = compare(x[k].t, x[k].id, y[k].t, y[k].id, 8, false);
            }
            return e;
        });
        if (skip_on_error(state, err)) return;
        for (auto _ : state) {
            if (engine == "embree") f.embree->intersect8(pf, std::span(reinterpret_cast<HitPacket<float>*>(hits.data()), hits.size()), true);
            else run(engine == "kernel" ? *f.bvh : *f.brute);
            benchmark::DoNotOptimize(hits.data());
        }
        set_rate_counters(state, double(rays.size() * 8));
        state.counters["ns_per_ray"] = benchmark::Counter(double(rays.size() * 8), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
        if (engine == "kernel" && sizeof(T) == 4 && visit_counts_available()) set_visit_counters(state, count_packet_visits(*f.bvh, pf), true);
    });
}

// The stream rows' rays: `incoherent` (incoherent_rays), or `pinhole-shuffled`, the pinhole
// packets' rays in a random order (a fixed seed), as a host that gathers a view's rays from
// elsewhere hands them over.
std::vector<Ray<float>> stream_rays(const std::string& kind, std::size_t n) {
    if (kind == "incoherent") return incoherent_rays(n);
    std::vector<Ray<float>> out;
    for (const RayPacket<float>& p : pinhole_packets())
        for (int l = 0; l < 8; ++l) out.push_back({p.ox[l], p.oy[l], p.oz[l], p.dx[l], p.dy[l], p.dz[l]});
    std::mt19937_64 g(20);
    std::shuffle(out.begin(), out.end(), g);
    return out;
}

template <class T>
void stream_row(const std::string& name, std::size_t n, const std::string& engine, const std::string& kind = "incoherent") {
    add(name, [name, n, engine, kind](benchmark::State& state) {
        Fixture& f = fixture(n);
        const auto rf = engine == "kernel_bruteforce" ? subset(stream_rays(kind, n), n) : stream_rays(kind, n);
        std::vector<Ray<T>> rays;
        if constexpr (sizeof(T) == 4) rays = rf; else rays = widen(rf);
        std::vector<Hit<T>> hits(rays.size());
        const std::string err = check_once(name, [&] {
            const std::size_t m = std::min<std::size_t>(rays.size(), 512);
            std::vector<Hit<T>> a(m), b(m);
            (void)f.bvh->intersect(std::span<const Ray<T>>(rays.data(), m), std::span(a));
            (void)f.brute->intersect(std::span<const Ray<T>>(rays.data(), m), std::span(b));
            std::string e;
            for (std::size_t i = 0; i < m && e.empty(); ++i) e = compare(&a[i].t, &a[i].id, &b[i].t, &b[i].id, 1, true);
            if (e.empty() && engine == "embree") {
                std::vector<Hit<float>> x(rf.size()), y(rf.size());
                f.embree->intersect1(rf, x);
                (void)f.bvh->intersect(std::span<const Ray<float>>(rf), std::span(y));
                std::size_t bad = 0;
                for (std::size_t i = 0; i < rf.size(); ++i) bad += compare(&x[i].t, &x[i].id, &y[i].t, &y[i].id, 1, false).empty() ? 0 : 1;
                if (bad > rf.size() / 1000) e = std::to_string(bad) + " rays differ from the kernel";
            }
            return e;
        });
        if (skip_on_error(state, err)) return;
        for (auto _ : state) {
            if (engine == "embree") f.embree->intersect1(rf, std::span(reinterpret_cast<Hit<float>*>(hits.data()), hits.size()));
            else (void)(engine == "kernel" ? *f.bvh : *f.brute).intersect(std::span<const Ray<T>>(rays), std::span(hits));
            benchmark::DoNotOptimize(hits.data());
        }
        set_rate_counters(state, double(rays.size()));
        state.counters["ns_per_ray"] = benchmark::Counter(double(rays.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
        if (engine == "kernel" && sizeof(T) == 4 && visit_counts_available()) set_visit_counters(state, count_stream_visits(*f.bvh, rf), true);
    });
}

void occluded_row(const std::string& name, std::size_t n, bool packets, const std::string& engine) {
    add(name, [name, n, packets, engine](benchmark::State& state) {
        Fixture& f = fixture(n);
        const auto rays = engine == "kernel_bruteforce" ? subset(shadow_rays(n), n) : shadow_rays(n);
        std::vector<RayPacket<float>> pk(rays.size() / 8);
        for (std::size_t k = 0; k < pk.size(); ++k)
            for (int l = 0; l < 8; ++l) {
                const Ray<float>& r = rays[8 * k + std::size_t(l)];
                pk[k].ox[l] = r.ox, pk[k].oy[l] = r.oy, pk[k].oz[l] = r.oz, pk[k].dx[l] = r.dx, pk[k].dy[l] = r.dy, pk[k].dz[l] = r.dz;
            }
        IntervalPacket<float> ip{};
        for (int l = 0; l < 8; ++l) ip.tmin[l] = float(f.bvh->epsilon()), ip.tmax[l] = 1;
        std::vector<Interval<float>> iv(rays.size(), Interval<float>{float(f.bvh->epsilon()), 1});
        std::vector<std::uint8_t> out(rays.size());
        std::vector<LaneMask> masks(pk.size());
        auto kernel = [&](const Scene& s, std::vector<std::uint8_t>& o) {
            if (packets) {
                for (std::size_t k = 0; k < pk.size(); ++k) {
                    (void)s.occluded(pk[k], ip, masks[k]);
                    for (int l = 0; l < 8; ++l) o[8 * k + std::size_t(l)] = (masks[k] >> l) & 1;
                }
            } else {
                (void)s.occluded(std::span<const Ray<float>>(rays), std::span<const Interval<float>>(iv), std::span(o));
            }
        };
        const std::string err = check_once(name, [&] {
            std::vector<std::uint8_t> a(rays.size()), b(rays.size());
            kernel(*f.bvh, a);
            if (engine == "embree") {
                f.embree->occluded1(rays, b, 1.0f);
                std::size_t bad = 0;
                for (std::size_t i = 0; i < a.size(); ++i) bad += a[i] != b[i];
                return bad > a.size() / 1000 ? std::to_string(bad) + " shadow rays differ from the kernel" : std::string();
            }
            const std::size_t m = std::min<std::size_t>(rays.size(), 512);
            (void)f.brute->occluded(std::span<const Ray<float>>(rays.data(), m), std::span<const Interval<float>>(iv.data(), m),
                                    std::span(b.data(), m));
            for (std::size_t i = 0; i < m; ++i)
                if (a[i] != b[i]) return "shadow ray " + std::to_string(i) + " differs from brute force";
            return std::string();
        });
        if (skip_on_error(state, err)) return;
        for (auto _ : state) {
            if (engine != "embree") kernel(engine == "kernel" ? *f.bvh : *f.brute, out);
            else if (packets) f.embree->occluded8(pk, masks, 1.0f);
            else f.embree->occluded1(rays, out, 1.0f);
            benchmark::DoNotOptimize(out.data());
        }
        set_rate_counters(state, double(rays.size()));
        state.counters["ns_per_ray"] = benchmark::Counter(double(rays.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
        if (engine == "kernel" && !packets && visit_counts_available()) set_visit_counters(state, count_occluded_visits(*f.bvh, rays, iv), true);
    });
}

void build_row(std::size_t n, const std::string& engine) {
    add("build/" + std::to_string(n) + "/" + engine, [n, engine](benchmark::State& state) {
        const auto spheres = scale_spheres(n);
        double bytes = 0, peak = 0;
        for (auto _ : state) {
            if (engine == "embree") {
                auto e = make_embree_spheres(spheres, 1e-6f);
                benchmark::DoNotOptimize(e.get());
                continue;
            }
            reset_peak();
            const std::size_t base = allocated_now();
            SceneBuilder b = scale_builder(spheres, Accel::automatic);
            auto s = b.build(Precisions::float_only);
            peak = double(allocated_peak() - base);
            bytes = double(s->memory_bytes());
            benchmark::DoNotOptimize(s->size());
        }
        if (engine == "kernel") {
            state.counters["scene_bytes_per_sphere"] = bytes / double(n);
            state.counters["peak_build_bytes_per_sphere"] = peak / double(n);
        }
    })->UseRealTime();
}

}  // namespace

void register_scale_benchmarks() {
    std::vector<std::size_t> counts(std::begin(kScaleCounts), std::end(kScaleCounts));
    if (huge_enabled()) counts.push_back(10000000);  // no brute-force rows: a pass would take minutes
    for (const std::size_t n : counts) {
        const std::string s = std::to_string(n);
        const bool brute = n < 10000000;
        packet_row<float>("scale/" + s + "/pinhole/packet/kernel/float", n, "kernel");
        packet_row<double>("scale/" + s + "/pinhole/packet/kernel/double", n, "kernel");
        if (brute) packet_row<float>("scale/" + s + "/pinhole/packet/kernel_bruteforce/float", n, "kernel_bruteforce");
        stream_row<float>("scale/" + s + "/incoherent/stream/kernel/float", n, "kernel");
        stream_row<double>("scale/" + s + "/incoherent/stream/kernel/double", n, "kernel");
        if (brute) stream_row<float>("scale/" + s + "/incoherent/stream/kernel_bruteforce/float", n, "kernel_bruteforce");
        stream_row<float>("scale/" + s + "/pinhole-shuffled/stream/kernel/float", n, "kernel", "pinhole-shuffled");
        for (const bool packets : {true, false}) {
            const std::string o = "occluded/" + s + (packets ? "/packet/" : "/stream/");
            occluded_row(o + "kernel/float", n, packets, "kernel");
            if (brute) occluded_row(o + "kernel_bruteforce/float", n, packets, "kernel_bruteforce");
            if (embree_available()) occluded_row(o + "embree/float", n, packets, "embree");
        }
        if (embree_available()) {
            packet_row<float>("scale/" + s + "/pinhole/packet/embree/float", n, "embree");
            stream_row<float>("scale/" + s + "/incoherent/stream/embree/float", n, "embree");
            stream_row<float>("scale/" + s + "/pinhole-shuffled/stream/embree/float", n, "embree", "pinhole-shuffled");
        }
    }
    // crossover/<n>/...: the BVH against brute force on small scenes (where Accel::automatic switches).
    for (const std::size_t n : {16, 32, 64, 128, 256, 512}) {
        const std::string c = "crossover/" + std::to_string(n);
        for (const auto& e : {std::string("kernel"), std::string("kernel_bruteforce")}) {
            packet_row<float>(c + "/pinhole/packet/" + e + "/float", n, e);
            stream_row<float>(c + "/incoherent/stream/" + e + "/float", n, e);
        }
    }
    for (const std::size_t n : {std::size_t(1000), std::size_t(10000), std::size_t(100000), std::size_t(1000000), std::size_t(4000000)}) {
        build_row(n, "kernel");
        if (embree_available()) build_row(n, "embree");
    }
}

}  // namespace lanecast::bench
