// The family registry, and the small helpers every generator shares.
#include <numerics/families.hpp>

#include "generators.hpp"

namespace numerics {

const char* to_string(Mode m) noexcept {
    switch (m) {
        case Mode::general: return "general";
        case Mode::coherent: return "coherent";
        case Mode::ortho: return "ortho";
    }
    return "?";
}

void add_sphere(Case& c, const lanecast::Vec3& centre, double radius) {
    Object o;
    o.sphere.center = centre;
    o.sphere.radius = radius;
    c.objects.push_back(o);
}

void add_plane(Case& c, const lanecast::Vec3& point, const lanecast::Vec3& normal) {
    Object o;
    o.is_sphere = false;
    o.plane.point = point;
    o.plane.normal = normal;
    c.objects.push_back(o);
}

const std::vector<FamilyInfo>& families() {
    using enum Mode;
    static const std::vector<FamilyInfo> all{
        {"regular", &gen::regular, {general, coherent, ortho}, "random spheres and planes, random rays"},
        {"far-small", &gen::far_small, {general, coherent, ortho}, "sphere at 1e2..1e7 radii, random orientation"},
        {"huge-near", &gen::huge_near, {general, coherent, ortho}, "R = 1e6, camera 1 above the surface"},
        {"tangent", &gen::tangent, {general, coherent, ortho}, "lines at r(1 + eta) from the centre, |eta| <= 0.1"},
        {"surface-origin", &gen::surface_origin, {general, coherent, ortho}, "origins on, inside, outside surfaces"},
        {"grazing-axis", &gen::grazing_axis, {general, coherent, ortho}, "axis-aligned planes at 1e-6..1e-2 rad"},
        {"grazing-oblique", &gen::grazing_oblique, {general, coherent, ortho}, "oblique planes at 1e-6..1e-2 rad"},
        {"unnormalized", &gen::unnormalized, {general, coherent}, "|d| = 1e-3..1e3"},
        {"nonfinite", &gen::nonfinite, {general, coherent}, "NaN, inf and zero components among valid rays"},
        {"overflow", &gen::overflow, {general, coherent, ortho}, "|o - c| = 1e19..1e24: |f|^2 overflows float"},
    };
    return all;
}

const FamilyInfo* find_family(std::string_view name) noexcept {
    for (const FamilyInfo& f : families())
        if (name == f.name) return &f;
    return nullptr;
}

std::uint64_t default_seed(std::string_view name, Mode mode) noexcept {
    // FNV-1a over the name, then the mode: stable across platforms and runs.
    std::uint64_t h = 1469598103934665603ull;
    for (const char ch : name) h = (h ^ std::uint64_t(static_cast<unsigned char>(ch))) * 1099511628211ull;
    return (h ^ std::uint64_t(mode)) * 1099511628211ull;
}

namespace gen {

lanecast::Ray<double> aimed(const lanecast::Vec3& target, const lanecast::Vec3& dir, double distance, double length) {
    const lanecast::Vec3 o = sub(target, scale(distance, dir));
    return {o.x, o.y, o.z, length * dir.x, length * dir.y, length * dir.z};
}

void disk_rays(Case& c, Mode mode, Rng& rng, const lanecast::Vec3& centre, double r, const lanecast::Vec3& w,
               double dist, int count, double reach) {
    const lanecast::Vec3 cam = sub(centre, scale(dist, w));
    for (int i = 0; i < count; ++i) {
        const lanecast::Vec3 target = add(centre, scale(rng.uniform(0, reach) * r, rng.direction_perpendicular(w)));
        const lanecast::Vec3 to = sub(target, cam);
        c.rays.push_back(mode == Mode::general ? aimed(target, unit(to), norm(to)) : aimed(target, w, dist));
    }
}

Case ortho_case(int hres, int vres, double s, double zw) {
    Case c;
    c.view.hres = hres, c.view.vres = vres, c.view.pixel_size = s, c.view.zw = zw;
    return c;
}

double pixel_x(const lanecast::ViewPlane& vp, int c) noexcept { return vp.pixel_size * (c - 0.5 * vp.hres + 0.5); }

}  // namespace gen
}  // namespace numerics
