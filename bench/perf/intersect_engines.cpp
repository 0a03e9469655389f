#include "intersect_engines.hpp"

#include "bench_util.hpp"
#include "embree_engine.hpp"

#include <limits>

namespace lanecast::bench {

namespace {

double bound(RayKind kind, bool is_float) {
    if (kind == RayKind::general) return is_float ? kBoundGeneralFloat : kBoundGeneralDouble;
    return is_float ? kBoundOrthoFloat : kBoundOrthoDouble;
}

/// Times `run(hits)` (one pass over the workload's rays); `check(hits)` runs once before.
/// limit_fraction is reported for brute-force engines only: Embree's BVH does not test every
/// object, so its tests/s (still rays × objects) can exceed any brute-force bound.
template <class T, class Run, class Check>
void run_intersect(benchmark::State& st, const std::string& name, const Workload& w, RayKind kind, bool brute_force,
                   Run&& run, Check&& check) {
    std::vector<HitPacket<T>> hits(static_cast<std::size_t>(kWorkloadPackets));
    const std::string& error = check_once(name, [&]() -> std::string {
        if (!run(hits)) return "intersect failed";
        return check(hits);
    });
    if (skip_on_error(st, error)) return;
    for (auto _ : st) {
        const bool ok = run(hits);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(hits.data());
        benchmark::ClobberMemory();
    }
    set_rate_counters(st, 8.0 * kWorkloadPackets, w.tests(), brute_force ? bound(kind, sizeof(T) == sizeof(float)) : 0);
}

/// One kernel pass over `packets` (RayPacket or CoherentPacket).
template <class T, class Packets>
bool kernel_pass(const Scene& scene, const Packets& packets, std::vector<HitPacket<T>>& hits) {
    bool ok = true;
    for (std::size_t k = 0; k < packets.size(); ++k) ok &= scene.intersect(packets[k], hits[k]) == Status::ok;
    return ok;
}

template <class T>
bool kernel_run(const Workload& w, RayKind kind, std::vector<HitPacket<T>>& hits) {
    const PacketSet<T>& set = w.packets<T>();
    return kind == RayKind::general ? kernel_pass<T>(w.scene->scene, set.general, hits)
                                    : kernel_pass<T>(w.scene->scene, set.coherent, hits);
}

/// Which lanes hold NaN origins: 1 → lane 3; 4 → lanes 0, 2, 4, 6; 8 → all.
bool is_nan_lane(int l, int nan_lanes) {
    return nan_lanes == 8 || (nan_lanes == 4 && l % 2 == 0) || (nan_lanes == 1 && l == 3);
}

/// Copies of `packets` with ox = NaN in the chosen lanes.
template <class Packet>
std::vector<Packet> with_nan(const std::vector<Packet>& packets, int nan_lanes) {
    std::vector<Packet> out = packets;
    for (Packet& p : out)
        for (int l = 0; l < 8; ++l)
            if (is_nan_lane(l, nan_lanes)) p.ox[l] = std::numeric_limits<float>::quiet_NaN();
    return out;
}

}  // namespace

template <class T>
void register_kernel_intersect(const std::string& name, const std::string& workload_name, RayKind kind) {
    add(name, [=](benchmark::State& st) {
        const Workload& w = workload(workload_name);
        const Tolerance tol =
            kernel_tolerance(sizeof(T) == sizeof(float) ? Precision::f32 : Precision::f64, w.scene->scene.quadratic());
        run_intersect<T>(
            st, name, w, kind, true, [&](std::vector<HitPacket<T>>& h) { return kernel_run<T>(w, kind, h); },
            [&](const std::vector<HitPacket<T>>& h) { return check_hits(w, kind, h, tol); });
    })->Unit(benchmark::kMicrosecond);
}

template void register_kernel_intersect<float>(const std::string&, const std::string&, RayKind);
template void register_kernel_intersect<double>(const std::string&, const std::string&, RayKind);

void register_scalar_ref_intersect(const std::string& name, const std::string& workload_name, RayKind kind) {
    add(name, [=](benchmark::State& st) {
        const Workload& w = workload(workload_name);
        const auto& rays = w.rays(kind);
        const auto run = [&](std::vector<HitPacket<double>>& h) {
            for (std::size_t k = 0; k < rays.size(); ++k)
                for (int l = 0; l < 8; ++l) {
                    const auto sr = w.scene->world->hit_bare_bones_objects(lane_ray(rays[k], l));
                    h[k].id[l] = sr.object_id, h[k].t[l] = sr.t;
                }
            return true;
        };
        run_intersect<double>(st, name, w, kind, true, run, [](const auto&) { return std::string(); });
    })->Unit(benchmark::kMicrosecond);
}

void register_embree_intersect(const std::string& name, const std::string& workload_name, RayKind kind) {
    add(name, [=](benchmark::State& st) {
        const Workload& w = workload(workload_name);
        const EmbreeEngine& e = embree_of(*w.scene);
        const auto& rays = kind == RayKind::general ? w.f.general : w.f.coherent_full;
        const auto run = [&](std::vector<HitPacket<float>>& h) {
            const FlushDenormals ftz_daz;  // only while Embree runs
            e.intersect(rays, h, kind == RayKind::coherent);
            return true;
        };
        run_intersect<float>(st, name, w, kind, false, run,
                             [&](const std::vector<HitPacket<float>>& h) { return check_hits(w, kind, h, Tolerance::embree()); });
    })->Unit(benchmark::kMicrosecond);
}

void register_nan_lanes(const std::string& name, const std::string& workload_name, RayKind kind, int nan_lanes) {
    add(name, [=](benchmark::State& st) {
        const Workload& w = workload(workload_name);
        const auto general = with_nan(w.f.general, nan_lanes);
        const auto coherent = with_nan(w.f.coherent, nan_lanes);
        const auto run = [&](std::vector<HitPacket<float>>& h) {
            return kind == RayKind::general ? kernel_pass<float>(w.scene->scene, general, h)
                                            : kernel_pass<float>(w.scene->scene, coherent, h);
        };
        // NaN lanes must be misses (id −1, t = +inf); every other lane is checked against the
        // reference like the NaN-free rows.
        const auto check = [&](const std::vector<HitPacket<float>>& h) -> std::string {
            for (std::size_t k = 0; k < h.size(); ++k)
                for (int l = 0; l < 8; ++l)
                    if (is_nan_lane(l, nan_lanes) &&
                        (h[k].id[l] != -1 || h[k].t[l] != std::numeric_limits<float>::infinity()))
                        return "packet " + std::to_string(k) + " lane " + std::to_string(l) + ": NaN lane is not a miss";
            unsigned nan_mask = 0;
            for (int l = 0; l < 8; ++l) nan_mask |= unsigned(is_nan_lane(l, nan_lanes)) << l;
            return check_hits(w, kind, h, kernel_tolerance(Precision::f32, w.scene->scene.quadratic()), nan_mask);
        };
        run_intersect<float>(st, name, w, kind, true, run, check);
    })->Unit(benchmark::kMicrosecond);
}

}  // namespace lanecast::bench
