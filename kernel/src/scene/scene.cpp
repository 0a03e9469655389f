// Scene: accessors, the variant report, and the dispatch of ray queries to the chosen kernels.
#include "scene/scene_impl.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace lanecast {

std::size_t Scene::size() const noexcept { return impl_->size(); }
std::size_t Scene::sphere_count() const noexcept { return impl_->spheres; }
std::size_t Scene::plane_count() const noexcept { return impl_->planes; }
bool Scene::is_sphere(int id) const noexcept { return impl_->is_sphere(std::size_t(id)); }
SphereDesc Scene::sphere(int id) const { return impl_->sphere(std::size_t(id)); }
PlaneDesc Scene::plane(int id) const { return impl_->plane(std::size_t(id)); }
Color Scene::color(int id) const {
    const auto i = std::size_t(id);
    return impl_->palette[i + 1];
}
Color Scene::background() const noexcept { return impl_->background; }
double Scene::epsilon() const noexcept { return impl_->epsilon; }
Quadratic Scene::quadratic() const noexcept { return impl_->quadratic; }
Isa Scene::isa() const noexcept { return impl_->isa; }
bool Scene::supports_float() const noexcept { return impl_->has_float; }
bool Scene::supports_double() const noexcept { return impl_->has_double; }

std::string Scene::describe() const {
    const Impl& m = *impl_;
    const char* kind = m.spheres && m.planes ? "mixed" : m.spheres ? "spheres-only" : m.planes ? "planes-only" : "empty";
    std::string precisions = m.has_float && m.has_double ? "float,double" : m.has_float ? "float" : "double";
    return std::string("isa=") + to_string(m.isa) +
           " quadratic=" + (m.quadratic == Quadratic::stable ? "stable" : "textbook") +
           " objects=" + std::to_string(m.size()) + " spheres=" + std::to_string(m.spheres) +
           " planes=" + std::to_string(m.planes) + " kernel=" + kind + " precisions=" + precisions +
           (m.accel == Accel::bvh ? " accel=bvh8 nodes=" + std::to_string(m.bvh.nodes.size()) +
                                        " leaves=" + std::to_string(m.bvh.leaves) + " depth=" + std::to_string(m.bvh.depth)
                                  : std::string(" accel=none"));
}

Accel Scene::accel() const noexcept { return impl_->accel; }

namespace {
template <class V>
std::size_t bytes(const V& v) noexcept { return v.capacity() * sizeof(typename V::value_type); }

template <class T>
std::size_t soa_bytes(const detail::SoaArrays<T>& a) noexcept {
    std::size_t n = 0;
    for (const auto* v : {&a.cx, &a.cy, &a.cz, &a.r, &a.r2, &a.sid, &a.px, &a.py, &a.pz, &a.nx, &a.ny, &a.nz, &a.pid})
        n += bytes(*v);
    return n;
}
}  // namespace

std::size_t Scene::memory_bytes() const noexcept {
    const Impl& m = *impl_;
    return sizeof(Impl) + bytes(m.bvh.nodes) + bytes(m.slot) + bytes(m.plane_desc) + bytes(m.palette) + bytes(m.palette8) + soa_bytes(m.f32) + soa_bytes(m.f64);
}

namespace {

// Hit points and unit outward normals of each lane's winner, after the reduction.
template <class T, class Packet>
void fill_geometry(const Scene::Impl& m, const Packet& p, const HitPacket<T>& h, HitGeometry<T>& g) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    for (int l = 0; l < kPacketSize; ++l) {
        const int id = h.id[l];
        if (id < 0) {
            g.px[l] = g.py[l] = g.pz[l] = g.nx[l] = g.ny[l] = g.nz[l] = nan;
            continue;
        }
        T dx, dy, dz;
        if constexpr (std::is_same_v<Packet, RayPacket<T>>) dx = p.dx[l], dy = p.dy[l], dz = p.dz[l];
        else dx = p.dx, dy = p.dy, dz = p.dz;
        const T t = h.t[l];
        g.px[l] = p.ox[l] + t * dx, g.py[l] = p.oy[l] + t * dy, g.pz[l] = p.oz[l] + t * dz;
        if (m.is_sphere(std::size_t(id))) {
            const SphereDesc s = m.sphere(std::size_t(id));
            const T inv_r = T(1) / T(s.radius);
            g.nx[l] = (g.px[l] - T(s.center.x)) * inv_r;
            g.ny[l] = (g.py[l] - T(s.center.y)) * inv_r;
            g.nz[l] = (g.pz[l] - T(s.center.z)) * inv_r;
        } else {
            const PlaneDesc& pl = m.plane(std::size_t(id));
            g.nx[l] = T(pl.normal.x), g.ny[l] = T(pl.normal.y), g.nz[l] = T(pl.normal.z);
        }
    }
}

template <class T>
void clear(HitPacket<T>& h) noexcept {
    for (int l = 0; l < kPacketSize; ++l) h.t[l] = std::numeric_limits<T>::infinity(), h.id[l] = -1;
}

// The span forms as in-place RayStream/HitStream views of the host's spans. An empty span gives
// an empty view of null pointers (its data() may be null, so no member of it is addressed),
// which the stream forms answer before reading a pointer.
template <class T>
RayStream<T> as_stream(std::span<const Ray<T>> rays, std::type_identity_t<const Interval<T>*> iv) noexcept {
    if (rays.empty()) return {};
    RayStream<T> rs{&rays.data()->ox, &rays.data()->dx, rays.size(), sizeof(Ray<T>) / sizeof(T)};
    if (iv != nullptr) rs.tmin = &iv->tmin, rs.tmax = &iv->tmax, rs.interval_stride = sizeof(Interval<T>) / sizeof(T);
    return rs;
}

template <class T>
HitStream<T> as_hits(std::span<Hit<T>> hits) noexcept {
    if (hits.empty()) return {};
    return {&hits.data()->t, &hits.data()->id, sizeof(Hit<T>) / sizeof(T), sizeof(Hit<T>) / sizeof(std::int32_t)};
}

// Whether a stream form's output may be written: a HitStream's pointers may each be null (that
// output is not wanted), an occlusion stream's bytes must exist.
template <class T>
bool writable(const HitStream<T>&) noexcept { return true; }
bool writable(const std::uint8_t* out) noexcept { return out != nullptr; }

using detail::KernelsFor;

/// One of KernelsFor<T>'s tables (packet, coherent, stream, ...): a kernel per variant.
template <class T, class Fn>
using KernelTable = Fn (KernelsFor<T>::*)[detail::kVariantCount];

/// The scene's kernel from `table`: its precision's set, its variant's entry.
template <class T, class Fn>
Fn kernel(const Scene::Impl& m, KernelTable<T, Fn> table) noexcept {
    return (m.kernels_for<T>().*table)[m.variant];
}

/// The packet forms of intersect (`table` = packet or coherent, as `rays` is): without precision
/// T, `hits` are cleared and the answer is unsupported_precision; else the kernel fills `hits`,
/// then `geometry` if given.
template <class T, class Packet, class Fn>
Status nearest(const Scene::Impl& m, KernelTable<T, Fn> table, const Packet& rays,
               std::type_identity_t<const IntervalPacket<T>*> intervals, HitPacket<T>& hits, LaneMask active,
               HitGeometry<T>* geometry) noexcept {
    if (!m.supports<T>()) return clear(hits), Status::unsupported_precision;
    kernel(m, table)(m.soa<T>().view, rays, intervals, hits, active);
    if (geometry != nullptr) fill_geometry(m, rays, hits, *geometry);
    return Status::ok;
}

/// The packet forms of occluded: `occluded` is 0 unless the kernel runs; without precision T the
/// answer is unsupported_precision.
template <class T>
Status any_hit(const Scene::Impl& m, const RayPacket<T>& rays, std::type_identity_t<const IntervalPacket<T>*> intervals,
               LaneMask& occluded, LaneMask active) noexcept {
    occluded = 0;
    if (!m.supports<T>()) return Status::unsupported_precision;
    occluded = kernel(m, &KernelsFor<T>::occluded)(m.soa<T>().view, rays, intervals, active);
    return Status::ok;
}

/// The stream forms (`table` = stream or occluded_stream, `out` its output), checked in this
/// order: without precision T, unsupported_precision; an empty stream, ok (no pointer is read);
/// a null origin or direction, or an output that cannot be written, invalid_argument; else the
/// kernel runs.
template <class T, class Fn, class Out>
Status run_stream(const Scene::Impl& m, KernelTable<T, Fn> table, const RayStream<T>& rays, const Out& out) noexcept {
    if (!m.supports<T>()) return Status::unsupported_precision;
    if (rays.count == 0) return Status::ok;
    if (rays.origin == nullptr || rays.direction == nullptr || !writable(out)) return Status::invalid_argument;
    kernel(m, table)(m.soa<T>().view, rays, out);
    return Status::ok;
}

}  // namespace

template <class T>
Status Scene::intersect(const RayPacket<T>& rays, HitPacket<T>& hits, LaneMask active,
                        HitGeometry<T>* geometry) const noexcept {
    return nearest(*impl_, &KernelsFor<T>::packet, rays, nullptr, hits, active, geometry);
}

template <class T>
Status Scene::intersect(const RayPacket<T>& rays, const IntervalPacket<T>& intervals, HitPacket<T>& hits,
                        LaneMask active, HitGeometry<T>* geometry) const noexcept {
    return nearest(*impl_, &KernelsFor<T>::packet, rays, &intervals, hits, active, geometry);
}

template <class T>
Status Scene::intersect(const CoherentPacket<T>& rays, HitPacket<T>& hits, LaneMask active,
                        HitGeometry<T>* geometry) const noexcept {
    return nearest(*impl_, &KernelsFor<T>::coherent, rays, nullptr, hits, active, geometry);
}

// The span forms check their sizes first, then answer as the stream forms on the in-place views.
template <class T>
Status Scene::intersect(std::span<const Ray<T>> rays, std::span<Hit<T>> hits) const noexcept {
    if (rays.size() != hits.size()) return Status::size_mismatch;
    return intersect(as_stream(rays, nullptr), as_hits(hits));
}

template <class T>
Status Scene::intersect(std::span<const Ray<T>> rays, std::span<const Interval<T>> intervals,
                        std::span<Hit<T>> hits) const noexcept {
    if (rays.size() != hits.size() || rays.size() != intervals.size()) return Status::size_mismatch;
    return intersect(as_stream(rays, intervals.data()), as_hits(hits));
}

template <class T>
Status Scene::intersect(const RayStream<T>& rays, const HitStream<T>& hits) const noexcept {
    return run_stream(*impl_, &KernelsFor<T>::stream, rays, hits);
}

template <class T>
Status Scene::occluded(const RayPacket<T>& rays, LaneMask& occluded, LaneMask active) const noexcept {
    return any_hit(*impl_, rays, nullptr, occluded, active);
}

template <class T>
Status Scene::occluded(const RayPacket<T>& rays, const IntervalPacket<T>& intervals, LaneMask& occluded,
                       LaneMask active) const noexcept {
    return any_hit(*impl_, rays, &intervals, occluded, active);
}

template <class T>
Status Scene::occluded(std::span<const Ray<T>> rays, std::span<std::uint8_t> occluded) const noexcept {
    if (rays.size() != occluded.size()) return Status::size_mismatch;
    return this->occluded(as_stream(rays, nullptr), occluded.data());
}

template <class T>
Status Scene::occluded(std::span<const Ray<T>> rays, std::span<const Interval<T>> intervals,
                       std::span<std::uint8_t> occluded) const noexcept {
    if (rays.size() != occluded.size() || rays.size() != intervals.size()) return Status::size_mismatch;
    return this->occluded(as_stream(rays, intervals.data()), occluded.data());
}

template <class T>
Status Scene::occluded(const RayStream<T>& rays, std::uint8_t* out) const noexcept {
    return run_stream(*impl_, &KernelsFor<T>::occluded_stream, rays, out);
}

#define LANECAST_SCENE_QUERIES(T)                                                                                  \
    template Status Scene::intersect(const RayPacket<T>&, HitPacket<T>&, LaneMask, HitGeometry<T>*) const noexcept; \
    template Status Scene::intersect(const RayPacket<T>&, const IntervalPacket<T>&, HitPacket<T>&, LaneMask,      \
                                     HitGeometry<T>*) const noexcept;                                             \
    template Status Scene::intersect(const CoherentPacket<T>&, HitPacket<T>&, LaneMask, HitGeometry<T>*)          \
        const noexcept;                                                                                           \
    template Status Scene::intersect(std::span<const Ray<T>>, std::span<Hit<T>>) const noexcept;                   \
    template Status Scene::intersect(std::span<const Ray<T>>, std::span<const Interval<T>>, std::span<Hit<T>>)    \
        const noexcept;                                                                                           \
    template Status Scene::intersect(const RayStream<T>&, const HitStream<T>&) const noexcept;                     \
    template Status Scene::occluded(const RayPacket<T>&, LaneMask&, LaneMask) const noexcept;                      \
    template Status Scene::occluded(const RayPacket<T>&, const IntervalPacket<T>&, LaneMask&, LaneMask)           \
        const noexcept;                                                                                           \
    template Status Scene::occluded(std::span<const Ray<T>>, std::span<std::uint8_t>) const noexcept;              \
    template Status Scene::occluded(std::span<const Ray<T>>, std::span<const Interval<T>>,                         \
                                    std::span<std::uint8_t>) const noexcept;                                      \
    template Status Scene::occluded(const RayStream<T>&, std::uint8_t*) const noexcept;
LANECAST_SCENE_QUERIES(float)
LANECAST_SCENE_QUERIES(double)
#undef LANECAST_SCENE_QUERIES

}  // namespace lanecast
