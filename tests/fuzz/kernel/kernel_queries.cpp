#include "kernel_queries.hpp"

#include <cstring>
#include <limits>

namespace lanecast_fuzz {
namespace {

using lanecast::Ray;

template <class T>
std::uint64_t bits(T v) {
    std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t> u;
    std::memcpy(&u, &v, sizeof u);
    return u;
}

template <class T>
Ray<T> narrow(const Ray<double>& r) {
    return {T(r.ox), T(r.oy), T(r.oz), T(r.dx), T(r.dy), T(r.dz)};
}

template <class T>
Ray<double> widen(const Ray<T>& r) {
    return {double(r.ox), double(r.oy), double(r.oz), double(r.dx), double(r.dy), double(r.dz)};
}

/// Records answers for one precision; `interval(i)` is ray i's (lo, hi) as the kernel sees it.
template <class T>
class Recorder {
public:
    Recorder(const lanecast::Scene& s, const KernelCase& c) : scene(s), kase(c) {
        for (const Ray<double>& r : c.rays) rays.push_back(narrow<T>(r));
        for (const auto& iv : c.intervals) intervals.push_back({T(iv.tmin), T(iv.tmax)});
    }
    const lanecast::Scene& scene;
    const KernelCase& kase;
    std::vector<Ray<T>> rays;
    std::vector<lanecast::Interval<T>> intervals;
    std::vector<Answer> out;

    lanecast::Interval<T> interval(std::size_t i, bool windowed) const {
        return windowed ? intervals[i] : lanecast::Interval<T>{T(scene.epsilon()), std::numeric_limits<T>::infinity()};
    }
    void nearest(const char* q, std::size_t i, const Ray<T>& asked, bool windowed, bool active, lanecast::Status s,
                 std::int32_t id, T t) {
        const auto iv = interval(i, windowed);
        out.push_back({q, AnswerKind::nearest, i, widen(asked), double(iv.tmin), double(iv.tmax), active, int(s), id,
                       bits(t), double(t)});
    }
    /// An occlusion answer paired with the nearest answer `pair` for the same ray and interval.
    void occlusion(const char* q, std::size_t pair, bool active, lanecast::Status s, bool occluded) {
        Answer a = out[pair];
        a.query = q, a.kind = AnswerKind::occlusion, a.active = active, a.status = int(s);
        a.id = occluded ? 1 : 0, a.t_bits = 0, a.t = 0, a.pair = std::ptrdiff_t(pair);
        out.push_back(a);
    }
};

template <class T>
lanecast::RayPacket<T> packet(const std::vector<Ray<T>>& rays, std::size_t first) {
    lanecast::RayPacket<T> p{};
    for (std::size_t l = 0; l < 8 && first + l < rays.size(); ++l) {
        const Ray<T>& r = rays[first + l];
        p.ox[l] = r.ox, p.oy[l] = r.oy, p.oz[l] = r.oz, p.dx[l] = r.dx, p.dy[l] = r.dy, p.dz[l] = r.dz;
    }
    return p;
}

template <class T>
void packets(Recorder<T>& rec, std::size_t first) {
    const std::size_t n = std::min<std::size_t>(8, rec.rays.size() - first);
    const lanecast::LaneMask mask = rec.kase.masks[first / 8] & lanecast::lanes_first(int(n));
    const lanecast::RayPacket<T> p = packet(rec.rays, first);
    lanecast::IntervalPacket<T> iv{};
    for (std::size_t l = 0; l < n; ++l) iv.tmin[l] = rec.intervals[first + l].tmin, iv.tmax[l] = rec.intervals[first + l].tmax;
    lanecast::HitPacket<T> h{};
    lanecast::HitGeometry<T> g{};
    auto lanes = [&](const char* q, lanecast::Status s, bool windowed, const Ray<T>* shared_dir) {
        for (std::size_t l = 0; l < n; ++l) {
            Ray<T> asked = rec.rays[first + l];
            if (shared_dir) asked.dx = shared_dir->dx, asked.dy = shared_dir->dy, asked.dz = shared_dir->dz;
            rec.nearest(q, first + l, asked, windowed, (mask >> l) & 1, s, h.id[l], h.t[l]);
        }
    };
    auto occluded = [&](const char* q, lanecast::Status s, lanecast::LaneMask occ, std::size_t nearest_base) {
        for (std::size_t l = 0; l < n; ++l) rec.occlusion(q, nearest_base + l, (mask >> l) & 1, s, (occ >> l) & 1);
    };
    lanecast::Status s = rec.scene.intersect(p, h, mask, &g);
    const std::size_t plain = rec.out.size();
    lanes("packet", s, false, nullptr);
    for (std::size_t l = 0; l < n; ++l) {
        const T* fields[6] = {g.px, g.py, g.pz, g.nx, g.ny, g.nz};
        for (int f = 0; f < 6; ++f) {
            Answer a = rec.out[plain + l];
            a.query = "packet/geometry", a.kind = AnswerKind::geometry, a.id = f;
            a.t_bits = bits(fields[f][l]), a.t = double(fields[f][l]);
            rec.out.push_back(a);
        }
    }
    lanecast::LaneMask occ = 0;
    s = rec.scene.occluded(p, occ, mask);
    occluded("occluded/packet", s, occ, plain);
    s = rec.scene.intersect(p, iv, h, mask);
    const std::size_t windowed = rec.out.size();
    lanes("packet+interval", s, true, nullptr);
    s = rec.scene.occluded(p, iv, occ, mask);
    occluded("occluded/packet+interval", s, occ, windowed);
    lanecast::CoherentPacket<T> cp{};
    std::memcpy(cp.ox, p.ox, sizeof cp.ox), std::memcpy(cp.oy, p.oy, sizeof cp.oy), std::memcpy(cp.oz, p.oz, sizeof cp.oz);
    const Ray<T> ortho{0, 0, 0, 0, 0, -1};
    const Ray<T>* first_ray = &rec.rays[first];
    for (const Ray<T>* d : {first_ray, &ortho}) {
        cp.dx = d->dx, cp.dy = d->dy, cp.dz = d->dz;
        s = rec.scene.intersect(cp, h, mask);
        lanes(d == &ortho ? "coherent(0,0,-1)" : "coherent", s, false, d);
    }
}

template <class T>
void streams(Recorder<T>& rec) {
    const std::size_t n = rec.rays.size();
    std::vector<lanecast::Hit<T>> hits(n);
    std::vector<std::uint8_t> occ(n);
    const std::span<const Ray<T>> rays(rec.rays);
    const std::span<const lanecast::Interval<T>> iv(rec.intervals);
    std::vector<T> rows(6 * n), tmin(n), tmax(n), t(n);
    std::vector<std::int32_t> id(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Ray<T>& r = rec.rays[i];
        const T row[6] = {r.ox, r.oy, r.oz, r.dx, r.dy, r.dz};
        std::memcpy(&rows[6 * i], row, sizeof row);
        tmin[i] = iv[i].tmin, tmax[i] = iv[i].tmax;
    }
    for (const bool windowed : {false, true}) {
        lanecast::Status s = windowed ? rec.scene.intersect(rays, iv, std::span<lanecast::Hit<T>>(hits))
                                      : rec.scene.intersect(rays, std::span<lanecast::Hit<T>>(hits));
        const std::size_t base = rec.out.size();
        for (std::size_t i = 0; i < n; ++i)
            rec.nearest(windowed ? "stream+interval" : "stream", i, rec.rays[i], windowed, true, s, hits[i].id, hits[i].t);
        s = windowed ? rec.scene.occluded(rays, iv, std::span<std::uint8_t>(occ)) : rec.scene.occluded(rays, std::span<std::uint8_t>(occ));
        for (std::size_t i = 0; i < n; ++i) rec.occlusion(windowed ? "occluded/stream+interval" : "occluded/stream", base + i, true, s, occ[i] != 0);
        const lanecast::RayStream<T> in{rows.data(), rows.data() + 3, n, 6, windowed ? tmin.data() : nullptr,
                                        windowed ? tmax.data() : nullptr, 1};
        s = rec.scene.intersect(in, lanecast::HitStream<T>{t.data(), id.data(), 1, 1});
        const std::size_t in_place = rec.out.size();
        for (std::size_t i = 0; i < n; ++i)
            rec.nearest(windowed ? "raystream+interval" : "raystream", i, rec.rays[i], windowed, true, s, id[i], t[i]);
        s = rec.scene.occluded(in, occ.data());
        for (std::size_t i = 0; i < n; ++i)
            rec.occlusion(windowed ? "occluded/raystream+interval" : "occluded/raystream", in_place + i, true, s, occ[i] != 0);
    }
}

}  // namespace

template <class T>
std::vector<Answer> ask_all(const lanecast::Scene& scene, const KernelCase& c) {
    Recorder<T> rec(scene, c);
    for (std::size_t first = 0; first < rec.rays.size(); first += 8) packets(rec, first);
    streams(rec);
    return std::move(rec.out);
}

template std::vector<Answer> ask_all<float>(const lanecast::Scene&, const KernelCase&);
template std::vector<Answer> ask_all<double>(const lanecast::Scene&, const KernelCase&);

}  // namespace lanecast_fuzz
