#include "reference_check.hpp"

#include <accuracy_bounds.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <type_traits>
#include <limits>

namespace lanecast::bench {

namespace {

using Ray = scalar_ref::Ray<double>;
using World = scalar_ref::World<double>;
using Sphere = scalar_ref::Sphere<double>;
using lanecast::bounds::kBand;

double norm(const scalar_ref::Vector3D<double>& v) { return std::sqrt(v * v); }

const Sphere* as_sphere(const World& w, std::int32_t id) {
    return dynamic_cast<const Sphere*>(w.objects[static_cast<std::size_t>(id)].get());
}

/// Inside an ambiguity band of object `id` for this ray, the suites' bands (tests/kernel/
/// support/oracle.hpp): near-tangent |Δ|/r² < kBand (textbook also aΔ/(f·d)² < kBand), origin
/// on the sphere |f·f − r²|/r² < kBand; for a plane the origin on it or the ray grazing it.
bool near_boundary(const World& w, const Ray& ray, std::int32_t id, bool textbook) {
    if (id < 0) return false;
    if (const Sphere* s = as_sphere(w, id)) {
        const auto f = ray.o - s->get_center();
        const double fd = f * ray.d, dd = ray.d * ray.d, r2 = s->get_radius() * s->get_radius();
        const double delta = r2 - ((f * f) - fd * fd / dd);
        if (std::fabs(delta) < kBand * r2 || std::fabs((f * f) - r2) < kBand * r2) return true;
        return textbook && std::fabs(dd * delta) < kBand * fd * fd;
    }
    const auto* p = static_cast<const scalar_ref::Plane<double>*>(w.objects[static_cast<std::size_t>(id)].get());
    const auto& n = p->get_normal();
    const auto ao = p->get_point() - ray.o;
    return std::fabs(ray.d * n) < kBand * norm(ray.d) * norm(n) || std::fabs(ao * n) < kBand * norm(ao) * norm(n);
}

/// The t at which object `id` alone is hit by `ray`, or NaN if it is not.
double object_t(const World& w, const Ray& ray, std::int32_t id) {
    scalar_ref::ShadeRec<double> sr(w);
    double t = 0;
    return w.objects[static_cast<std::size_t>(id)]->hit(ray, t, sr) ? t : std::nan("");
}

template <class T>
double ulp_distance(T a, T b) {
    using U = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
    U ia, ib;
    std::memcpy(&ia, &a, sizeof a);
    std::memcpy(&ib, &b, sizeof b);
    if (ia < 0) ia = std::numeric_limits<U>::min() - ia;
    if (ib < 0) ib = std::numeric_limits<U>::min() - ib;
    // The difference in integers: converting 64-bit patterns to double first rounds them to
    // multiples of 2^10, so 2 ulps could read as 1024 (found by fuzz_rays_csv).
    using UU = std::make_unsigned_t<U>;
    return double(ia > ib ? UU(ia) - UU(ib) : UU(ib) - UU(ia));
}

/// The t error of a hit on `id` in the bound's unit, and the bound.
std::pair<double, double> t_error(const World& w, const Ray& ray, std::int32_t id, double t, double ref_t,
                                  const Tolerance& tol) {
    namespace b = lanecast::bounds;
    const bool stable = tol.quadratic == Quadratic::stable;
    const Sphere* s = as_sphere(w, id);
    if (tol.is_float) {
        if (s == nullptr) return {std::fabs(t - ref_t) / std::fabs(ref_t), b::kFloatVsDoubleRelative.max};
        const double scale = norm(ray.o) + norm(s->get_center()) + s->get_radius();
        const double u = std::numeric_limits<float>::epsilon() / 2;
        return {std::fabs(t - ref_t) * norm(ray.d) / (u * scale),
                stable ? b::kMaxNormalizedStable : b::kMaxNormalizedTextbook};
    }
    const bool ortho = ray.d.x == 0 && ray.d.y == 0 && ray.d.z == -1;
    if (!ortho) return {ulp_distance(t, ref_t), b::general_bound<double>(stable).max};
    if (!stable || s == nullptr) return {ulp_distance(t, ref_t), stable ? b::kOrthoStable.max : b::kOrthoTextbook.max};
    const double scale = norm(ray.o - s->get_center()) + s->get_radius();
    const double ulp = std::nextafter(scale, INFINITY) - scale;
    return {std::fabs(t - ref_t) / ulp, b::kOrthoStable.max};
}

std::string describe(const RefHit& ref, std::int32_t id, double t) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "engine id %d t %.17g, reference id %d t %.17g", int(id), t, int(ref.id), ref.t);
    return buf;
}

}  // namespace

Tolerance kernel_tolerance(Precision p, Quadratic q) { return {p == Precision::f32, q}; }

RefHit reference_hit(const World& w, const Ray& ray) {
    const auto sr = w.hit_bare_bones_objects(ray);
    return {sr.object_id, sr.t};
}

std::string check_hit(const World& w, const Ray& ray, const RefHit& ref, std::int32_t id, double t,
                      const Tolerance& tol) {
    const bool textbook = tol.quadratic == Quadratic::textbook;
    if (id == ref.id) {
        if (id < 0) return {};
        const auto [error, bound] = t_error(w, ray, id, t, ref.t, tol);
        if (error <= bound) return {};
        // Inside the object's ambiguity band t itself is ill-conditioned, and the suites exclude
        // such rays from their t bounds too (docs/design.md §7): a ray tangent to a sphere from
        // its surface, o = (85, -0, 0.04), d = (0, 0, -1) on r = 85, has t = c/q with
        // c = |f|² − r² cancelling (float: 0.0366 for 0.04; found by fuzz_rays_csv).
        if (near_boundary(w, ray, id, textbook)) return {};
        return "t out of bounds (" + std::to_string(error) + " > " + std::to_string(bound) + "): " + describe(ref, id, t);
    }
    if (id < -1 || id >= static_cast<std::int32_t>(w.objects.size())) return "invalid id: " + describe(ref, id, t);
    if (near_boundary(w, ray, id, textbook) || near_boundary(w, ray, ref.id, textbook)) return {};
    if (id >= 0 && ref.id >= 0 && std::fabs(object_t(w, ray, id) - ref.t) <= kBand * std::fabs(ref.t)) return {};
    return "id mismatch: " + describe(ref, id, t);
}

}  // namespace lanecast::bench
