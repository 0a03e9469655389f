#include "intersect_workloads.hpp"

#include <lanecast/scenefile/random_scene.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

namespace lanecast::bench {

namespace {

using scenefile::SplitMix64;

struct Box {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    void add(const Vec3& p, double r) {
        lo = {std::min(lo.x, p.x - r), std::min(lo.y, p.y - r), std::min(lo.z, p.z - r)};
        hi = {std::max(hi.x, p.x + r), std::max(hi.y, p.y + r), std::max(hi.z, p.z + r)};
    }
};

/// The spheres' bounding box; a plane, being unbounded, contributes the box the random scenes
/// and the planes' points are drawn from ([−100, 100]² × [−200, 50]).
Box bounds(const Scene& s) {
    Box b;
    for (int id = 0; id < int(s.size()); ++id) {
        if (s.is_sphere(id)) {
            b.add(s.sphere(id).center, s.sphere(id).radius);
        } else {
            b.add({-100, -100, -200}, 0);
            b.add({100, 100, 50}, 0);
        }
    }
    return b;
}

/// Rounded to float, so that float and double packets hold the same value.
double as_float(double x) { return double(float(x)); }

Vec3 unit_vector(SplitMix64& rng) {
    for (;;) {
        const Vec3 v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
        if (n > 0.25 && n <= 1) return {v.x / n, v.y / n, v.z / n};
    }
}

template <class T>
void put(RayPacket<T>& p, int l, const Vec3& o, const Vec3& d) {
    p.ox[l] = T(o.x), p.oy[l] = T(o.y), p.oz[l] = T(o.z), p.dx[l] = T(d.x), p.dy[l] = T(d.y), p.dz[l] = T(d.z);
}

template <class T>
void add_packets(PacketSet<T>& set, const std::vector<Vec3>& go, const std::vector<Vec3>& gd,
                 const std::vector<Vec3>& co) {
    for (std::size_t k = 0; k < go.size() / 8; ++k) {
        RayPacket<T> g{}, cf{};
        CoherentPacket<T> c{};
        for (int l = 0; l < 8; ++l) {
            const std::size_t i = 8 * k + std::size_t(l);
            put(g, l, go[i], gd[i]);
            put(cf, l, co[i], {0, 0, -1});
            c.ox[l] = T(co[i].x), c.oy[l] = T(co[i].y), c.oz[l] = T(co[i].z);
        }
        set.general.push_back(g), set.coherent.push_back(c), set.coherent_full.push_back(cf);
    }
}

std::unique_ptr<Workload> make_workload(const BenchScene& scene) {
    auto w = std::make_unique<Workload>();
    w->scene = &scene;
    const Box b = bounds(scene.scene);
    const Vec3 mid{(b.lo.x + b.hi.x) / 2, (b.lo.y + b.hi.y) / 2, (b.lo.z + b.hi.z) / 2};
    const double radius = std::max(1.0, std::hypot(b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z));
    SplitMix64 rng(0x1a2ecab7);
    std::vector<Vec3> go, gd, co;
    for (int i = 0; i < 8 * kWorkloadPackets; ++i) {
        const Vec3 u = unit_vector(rng);
        const Vec3 o{as_float(mid.x + radius * u.x), as_float(mid.y + radius * u.y), as_float(mid.z + radius * u.z)};
        const Vec3 target{rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y), rng.uniform(b.lo.z, b.hi.z)};
        go.push_back(o);
        gd.push_back({as_float(target.x - o.x), as_float(target.y - o.y), as_float(target.z - o.z)});
        const double x = rng.uniform(b.lo.x, b.hi.x), y = rng.uniform(b.lo.y, b.hi.y);
        co.push_back({as_float(x), as_float(y), as_float(std::max(100.0, b.hi.z + 1))});
    }
    add_packets(w->f, go, gd, co);
    add_packets(w->d, go, gd, co);
    return w;
}

/// `planes` seeded random planes (points in the random scenes' box, any orientation); with
/// spheres_per_plane > 0, that many spheres of random_scene(planes · spheres_per_plane) before
/// each plane, so that ids interleave the two kinds.
scenefile::SceneDescription plane_scene(std::size_t planes, std::size_t spheres_per_plane) {
    scenefile::SceneDescription desc;
    desc.name = "planes";
    const Scene* spheres = spheres_per_plane > 0 ? &random_scene(planes * spheres_per_plane).scene : nullptr;
    SplitMix64 rng(planes);
    for (std::size_t i = 0; i < planes; ++i) {
        for (std::size_t k = 0; k < spheres_per_plane; ++k) {
            const int id = int(i * spheres_per_plane + k);
            SphereDesc s = spheres->sphere(id);
            s.color = spheres->color(id);
            desc.builder.add(s);
        }
        PlaneDesc p;
        p.point = {rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-200, 50)};
        p.normal = unit_vector(rng);
        p.color = {float(rng.uniform(0.2, 1)), float(rng.uniform(0.2, 1)), float(rng.uniform(0.2, 1))};
        desc.builder.add(p);
    }
    desc.object_count = planes * (spheres_per_plane + 1);
    return desc;
}

const BenchScene& workload_scene(const std::string& name) {
    static std::map<std::string, std::unique_ptr<BenchScene>> owned;
    if (name.starts_with("spheres:")) return random_scene(std::stoul(name.substr(8)));
    auto& slot = owned[name];
    if (!slot) slot = make_bench_scene(name == "mixed" ? plane_scene(4, 8) : plane_scene(std::stoul(name.substr(7)), 0));
    return *slot;
}

}  // namespace

const char* to_string(RayKind k) noexcept { return k == RayKind::general ? "general" : "coherent"; }

const Workload& workload(const std::string& name) {
    static std::map<std::string, std::unique_ptr<Workload>> cache;
    auto& slot = cache[name];
    if (!slot) slot = make_workload(workload_scene(name));
    return *slot;
}

const std::vector<RefHit>& Workload::reference(RayKind kind) const {
    std::vector<RefHit>& r = ref[kind == RayKind::general ? 0 : 1];
    const auto& packets = rays(kind);
    if (r.empty())
        for (std::size_t i = 0; i < 8 * packets.size(); ++i)
            r.push_back(reference_hit(*scene->world, lane_ray(packets[i / 8], int(i % 8))));
    return r;
}

scalar_ref::Ray<double> lane_ray(const RayPacket<double>& p, int l) {
    return {{p.ox[l], p.oy[l], p.oz[l]}, {p.dx[l], p.dy[l], p.dz[l]}};
}

template <class T>
std::string check_hits(const Workload& w, RayKind kind, const std::vector<HitPacket<T>>& hits, const Tolerance& tol,
                       unsigned skip_lanes) {
    const auto& rays = w.rays(kind);
    const auto& ref = w.reference(kind);
    std::string first;
    std::size_t failures = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
        const std::size_t k = i / 8;
        const int l = int(i % 8);
        if ((skip_lanes >> l) & 1u) continue;
        const std::string why =
            check_hit(*w.scene->world, lane_ray(rays[k], l), ref[i], hits[k].id[l], double(hits[k].t[l]), tol);
        if (!why.empty() && failures++ == 0)
            first = "ray " + std::to_string(i) + " (packet " + std::to_string(k) + ", lane " + std::to_string(l) + "): " + why;
    }
    if (failures == 0) return {};
    return first + " (" + std::to_string(failures) + " of " + std::to_string(ref.size()) + " rays fail)";
}

template std::string check_hits(const Workload&, RayKind, const std::vector<HitPacket<float>>&, const Tolerance&,
                                  unsigned);
template std::string check_hits(const Workload&, RayKind, const std::vector<HitPacket<double>>&, const Tolerance&,
                                  unsigned);

}  // namespace lanecast::bench
