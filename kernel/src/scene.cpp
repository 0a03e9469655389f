// Scene: accessors, the variant report, and the dispatch of ray queries to the chosen kernels.
#include "scene_impl.hpp"

#include <cmath>
#include <limits>

namespace lanecast {

std::size_t Scene::size() const noexcept { return impl_->objects.size(); }
std::size_t Scene::sphere_count() const noexcept { return impl_->spheres; }
std::size_t Scene::plane_count() const noexcept { return impl_->planes; }
bool Scene::is_sphere(int id) const noexcept { return impl_->objects[std::size_t(id)].is_sphere; }
SphereDesc Scene::sphere(int id) const { return impl_->objects[std::size_t(id)].sphere; }
PlaneDesc Scene::plane(int id) const { return impl_->objects[std::size_t(id)].plane; }
Color Scene::color(int id) const {
    const auto& o = impl_->objects[std::size_t(id)];
    return o.is_sphere ? o.sphere.color : o.plane.color;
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
           " objects=" + std::to_string(m.objects.size()) + " spheres=" + std::to_string(m.spheres) +
           " planes=" + std::to_string(m.planes) + " kernel=" + kind + " precisions=" + precisions;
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
        const auto& o = m.objects[std::size_t(id)];
        if (o.is_sphere) {
            const T inv_r = T(1) / T(o.sphere.radius);
            g.nx[l] = (g.px[l] - T(o.sphere.center.x)) * inv_r;
            g.ny[l] = (g.py[l] - T(o.sphere.center.y)) * inv_r;
            g.nz[l] = (g.pz[l] - T(o.sphere.center.z)) * inv_r;
        } else {
            g.nx[l] = T(o.plane.normal.x), g.ny[l] = T(o.plane.normal.y), g.nz[l] = T(o.plane.normal.z);
        }
    }
}

template <class T>
void clear(HitPacket<T>& h) noexcept {
    for (int l = 0; l < kPacketSize; ++l) h.t[l] = std::numeric_limits<T>::infinity(), h.id[l] = -1;
}

}  // namespace

template <class T>
Status Scene::intersect(const RayPacket<T>& rays, HitPacket<T>& hits, LaneMask active,
                        HitGeometry<T>* geometry) const noexcept {
    const Impl& m = *impl_;
    if (!m.supports<T>()) return clear(hits), Status::unsupported_precision;
    m.kernels_for<T>().packet[m.variant](m.soa<T>().view, rays, hits, active);
    if (geometry != nullptr) fill_geometry(m, rays, hits, *geometry);
    return Status::ok;
}

template <class T>
Status Scene::intersect(const CoherentPacket<T>& rays, HitPacket<T>& hits, LaneMask active,
                        HitGeometry<T>* geometry) const noexcept {
    const Impl& m = *impl_;
    if (!m.supports<T>()) return clear(hits), Status::unsupported_precision;
    m.kernels_for<T>().coherent[m.variant](m.soa<T>().view, rays, hits, active);
    if (geometry != nullptr) fill_geometry(m, rays, hits, *geometry);
    return Status::ok;
}

template <class T>
Status Scene::intersect(std::span<const Ray<T>> rays, std::span<Hit<T>> hits) const noexcept {
    const Impl& m = *impl_;
    if (rays.size() != hits.size()) return Status::size_mismatch;
    if (!m.supports<T>()) return Status::unsupported_precision;
    m.kernels_for<T>().stream[m.variant](m.soa<T>().view, rays.data(), hits.data(), rays.size());
    return Status::ok;
}

template Status Scene::intersect(const RayPacket<float>&, HitPacket<float>&, LaneMask, HitGeometry<float>*) const noexcept;
template Status Scene::intersect(const RayPacket<double>&, HitPacket<double>&, LaneMask, HitGeometry<double>*) const noexcept;
template Status Scene::intersect(const CoherentPacket<float>&, HitPacket<float>&, LaneMask, HitGeometry<float>*) const noexcept;
template Status Scene::intersect(const CoherentPacket<double>&, HitPacket<double>&, LaneMask, HitGeometry<double>*) const noexcept;
template Status Scene::intersect(std::span<const Ray<float>>, std::span<Hit<float>>) const noexcept;
template Status Scene::intersect(std::span<const Ray<double>>, std::span<Hit<double>>) const noexcept;

}  // namespace lanecast
