#include "reference_check.hpp"

#include <cmath>

namespace lanecast::bench {

namespace {

using Ray = scalar_ref::Ray<double>;
using World = scalar_ref::World<double>;

double norm(const scalar_ref::Vector3D<double>& v) { return std::sqrt(v * v); }

/// Inside the ambiguity band of object `id` for this ray: a sphere the ray nearly grazes, or a
/// plane the ray is nearly parallel to. Either may be answered hit or miss by a float engine.
bool near_boundary(const World& w, const Ray& ray, std::int32_t id, const Tolerance& tol) {
    if (id < 0) return false;
    const auto* object = w.objects[static_cast<std::size_t>(id)].get();
    if (const auto* s = dynamic_cast<const scalar_ref::Sphere<double>*>(object)) {
        const auto f = ray.o - s->get_center();
        const double fd = f * ray.d, dd = ray.d * ray.d, r = s->get_radius();
        const double l2 = (f * f) - fd * fd / dd;
        const double scale = norm(f) + r;
        return std::fabs(l2 - r * r) <= tol.band * scale * scale;
    }
    const auto* p = static_cast<const scalar_ref::Plane<double>*>(object);
    const auto& n = p->get_normal();
    return std::fabs(ray.d * n) <= tol.band * norm(ray.d) * norm(n);
}

/// The t at which object `id` alone is hit by `ray`, or NaN if it is not.
double object_t(const World& w, const Ray& ray, std::int32_t id) {
    scalar_ref::ShadeRec<double> sr(w);
    double t = 0;
    return w.objects[static_cast<std::size_t>(id)]->hit(ray, t, sr) ? t : std::nan("");
}

std::string describe(const RefHit& ref, std::int32_t id, double t) {
    return "engine id " + std::to_string(id) + " t " + std::to_string(t) + ", reference id " +
           std::to_string(ref.id) + " t " + std::to_string(ref.t);
}

}  // namespace

RefHit reference_hit(const World& w, const Ray& ray) {
    const auto sr = w.hit_bare_bones_objects(ray);
    return {sr.object_id, sr.t};
}

std::string check_hit(const World& w, const Ray& ray, const RefHit& ref, std::int32_t id, double t,
                      const Tolerance& tol) {
    const double t_scale = ref.id >= 0 ? std::fabs(ref.t) * norm(ray.d) : 0.0;
    const double scale = norm(ray.o) + t_scale + 1;
    if (id == ref.id) {
        if (id < 0 || std::fabs(t - ref.t) <= tol.t_rel * scale) return {};
        return "t out of bounds: " + describe(ref, id, t);
    }
    if (id >= static_cast<std::int32_t>(w.objects.size())) return "invalid id: " + describe(ref, id, t);
    if (near_boundary(w, ray, id, tol) || near_boundary(w, ray, ref.id, tol)) return {};
    if (id >= 0 && ref.id >= 0 && std::fabs(object_t(w, ray, id) - ref.t) <= tol.t_rel * scale) return {};
    return "id mismatch: " + describe(ref, id, t);
}

}  // namespace lanecast::bench
