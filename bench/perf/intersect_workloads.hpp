#pragma once
/// \file intersect_workloads.hpp
/// Scenes and rays of the packet-API benchmarks. Every engine gets the same rays: they are
/// generated in double and rounded to float once, so the float and double packets hold the
/// same values.
#include "bench_scenes.hpp"
#include "reference_check.hpp"

#include <lanecast/lanecast.hpp>

#include <string>
#include <vector>

namespace lanecast::bench {

/// general: random origins on a sphere around the scene, aimed at random points of its
/// bounding box (RayPacket). coherent: d = (0, 0, −1), origins over the box's x–y extent above
/// it (CoherentPacket; the orthographic case).
enum class RayKind { general, coherent };

[[nodiscard]] const char* to_string(RayKind k) noexcept;

/// The packets of one precision.
template <class T>
struct PacketSet {
    std::vector<RayPacket<T>> general;
    std::vector<CoherentPacket<T>> coherent;
    std::vector<RayPacket<T>> coherent_full;  ///< the coherent rays with d in every lane (Embree, reference)
};

/// Rays per workload and kind: 4096 (512 packets).
inline constexpr int kWorkloadPackets = 512;

struct Workload {
    const BenchScene* scene = nullptr;
    PacketSet<float> f;
    PacketSet<double> d;
    mutable std::vector<RefHit> ref[2];  ///< per RayKind, computed on first use

    template <class T>
    [[nodiscard]] const PacketSet<T>& packets() const {
        if constexpr (sizeof(T) == sizeof(float)) return f; else return d;
    }
    /// The packets of `kind` as full RayPackets in double (the reference's input).
    [[nodiscard]] const std::vector<RayPacket<double>>& rays(RayKind kind) const {
        return kind == RayKind::general ? d.general : d.coherent_full;
    }
    /// The reference's answers for every ray; entry i is packet i / 8, lane i % 8 (~4 s per
    /// kind at 100000 spheres, once per workload).
    [[nodiscard]] const std::vector<RefHit>& reference(RayKind kind) const;
    /// Ray–object tests per pass over one kind's rays.
    [[nodiscard]] double tests() const { return 8.0 * kWorkloadPackets * double(scene->scene.size()); }
};

/// "spheres:N" (random_scene(N)), "planes:N" (N seeded random planes), or "mixed" (32 random
/// spheres with a plane after every 8); built once and cached.
[[nodiscard]] const Workload& workload(const std::string& name);

/// Lane `l` of `p` as a reference ray.
[[nodiscard]] scalar_ref::Ray<double> lane_ray(const RayPacket<double>& p, int l);

/// Empty if every lane of `hits` passes check_hit against the reference for `kind`, else the
/// first failure and the number of failing rays. Lanes in `skip_lanes` (bit l = lane l of every
/// packet) are not compared: the caller checks them (NaN lanes).
template <class T>
[[nodiscard]] std::string check_hits(const Workload& w, RayKind kind, const std::vector<HitPacket<T>>& hits,
                                     const Tolerance& tol, unsigned skip_lanes = 0);

}  // namespace lanecast::bench
