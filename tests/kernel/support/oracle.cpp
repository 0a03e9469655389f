#include "oracle.hpp"

#include <algorithm>
#include <cmath>

namespace lctest {

using V = scalar_ref::Vector3D<double>;

namespace {

double len(const V& v) { return std::sqrt(v * v); }

bool sphere_band(const scalar_ref::Sphere<double>& s, const scalar_ref::Ray<double>& ray, bool textbook) {
    const V f = ray.o - s.get_center();
    const double r2 = s.get_radius() * s.get_radius();
    const double a = ray.d * ray.d, fd = f * ray.d;
    const V perp = f - (fd / a) * ray.d;
    const double delta = r2 - perp * perp;
    if (std::fabs(delta) < kBand * r2) return true;
    if (textbook && std::fabs(a * delta) < kBand * fd * fd) return true;
    return std::fabs(f * f - r2) < kBand * r2;
}

bool plane_band(const scalar_ref::Plane<double>& p, const scalar_ref::Ray<double>& ray) {
    const V ao = p.get_point() - ray.o;
    const V& n = p.get_normal();
    return std::fabs(ao * n) < kBand * len(ao) || std::fabs(ray.d * n) < kBand * len(ray.d);
}

}  // namespace

bool in_ambiguity_band(const scalar_ref::World<double>& w, const scalar_ref::Ray<double>& ray, bool textbook) {
    std::vector<double> roots;
    scalar_ref::ShadeRec<double> sr(w);
    for (const auto& obj : w.objects) {
        if (const auto* s = dynamic_cast<const scalar_ref::Sphere<double>*>(obj.get())) {
            if (sphere_band(*s, ray, textbook)) return true;
        } else if (const auto* p = dynamic_cast<const scalar_ref::Plane<double>*>(obj.get())) {
            if (plane_band(*p, ray)) return true;
        }
        double t = 0;
        if (obj->hit(ray, t, sr)) roots.push_back(t);
    }
    if (roots.size() < 2) return false;
    std::partial_sort(roots.begin(), roots.begin() + 2, roots.end());
    return roots[1] - roots[0] <= kBand * std::fabs(roots[0]);
}

}  // namespace lctest
