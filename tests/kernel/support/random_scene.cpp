#include "random_scene.hpp"

#include <cmath>

namespace lctest {

using lanecast::Vec3;

const char* name(Mix m) {
    switch (m) {
        case Mix::spheres: return "spheres";
        case Mix::planes: return "planes";
        case Mix::mixed: return "mixed";
    }
    return "?";
}

ObjectDesc sphere(Vec3 c, double r) {
    ObjectDesc o;
    o.is_sphere = true;
    o.sphere = {c, r, {1, 1, 1}};
    return o;
}

ObjectDesc plane(Vec3 p, Vec3 n) {
    ObjectDesc o;
    o.is_sphere = false;
    o.plane = {p, n, {1, 1, 1}};
    return o;
}

std::vector<ObjectDesc> random_objects(Rng& rng, int count, Mix mix) {
    std::vector<ObjectDesc> out;
    for (int i = 0; i < count; ++i) {
        bool is_sphere = mix == Mix::spheres || (mix == Mix::mixed && rng.chance(0.75));
        if (mix == Mix::mixed && count >= 2 && i == count - 1) {
            bool any_sphere = false, any_plane = false;
            for (const auto& o : out) (o.is_sphere ? any_sphere : any_plane) = true;
            if (!any_sphere) is_sphere = true;
            if (!any_plane) is_sphere = false;
        }
        if (is_sphere) {
            out.push_back(sphere(rng.in_cube(10), rng.uniform(0.3, 4)));
        } else {
            const Vec3 n = rng.unit_vector();
            out.push_back(plane(rng.in_cube(12), {n.x * rng.uniform(0.2, 5), n.y * rng.uniform(0.2, 5), n.z * rng.uniform(0.2, 5)}));
        }
        const float c = float(i % 7) / 7.0f;
        (is_sphere ? out.back().sphere.color : out.back().plane.color) = {c, 1 - c, 0.5f};
    }
    return out;
}

lanecast::SceneBuilder builder_for(const std::vector<ObjectDesc>& objects, const Config& c, double epsilon) {
    lanecast::SceneBuilder b;
    for (const auto& o : objects) {
        if (o.is_sphere) b.add(o.sphere);
        else b.add(o.plane);
    }
    b.isa(c.isa).quadratic(c.quadratic).epsilon(epsilon);
    return b;
}

namespace {

// Index of a random sphere of the scene, or −1 if it has none.
int random_sphere(Rng& rng, const lanecast::Scene& scene) {
    if (scene.sphere_count() == 0) return -1;
    for (;;) {
        const int id = rng.below(int(scene.size()));
        if (scene.is_sphere(id)) return id;
    }
}

}  // namespace

lanecast::Ray<double> random_ray(Rng& rng, const lanecast::Scene& scene) {
    Vec3 o = rng.in_cube(15), d = rng.unit_vector();
    const double u = rng.unit();
    const int id = random_sphere(rng, scene);
    if (id >= 0 && u < 0.70) {
        const lanecast::SphereDesc s = scene.sphere(id);
        if (u < 0.40) {  // aimed at a point near the sphere: hits and near misses
            const Vec3 target = axpy(s.center, s.radius * rng.uniform(0, 1.2), rng.unit_vector());
            if (std::fabs(target.x - o.x) + std::fabs(target.y - o.y) + std::fabs(target.z - o.z) > 1e-3)
                d = normalized(minus(target, o));
        } else if (u < 0.55) {  // from inside: the far side (Figure 3.8, ray 3)
            o = axpy(s.center, s.radius * rng.uniform(0, 0.98), rng.unit_vector());
        } else {  // the sphere lies behind the origin: roots t < 0 only (Figure 3.8, ray 1)
            const Vec3 away = rng.unit_vector();
            o = axpy(s.center, s.radius * rng.uniform(1.05, 4), away);
            d = normalized(axpy(away, 0.3, rng.unit_vector()));
            if (d.x * away.x + d.y * away.y + d.z * away.z < 0) d = scaled(d, -1);
        }
    }
    d = scaled(d, rng.log_uniform(0.1, 10));
    return {o.x, o.y, o.z, d.x, d.y, d.z};
}

Vec3 random_origin(Rng& rng, const lanecast::Scene& scene, const Vec3& d) {
    const double u = rng.unit();
    const int id = random_sphere(rng, scene);
    if (id < 0 || u >= 0.8) return rng.in_cube(15);
    const lanecast::SphereDesc s = scene.sphere(id);
    if (u < 0.2) return axpy(s.center, s.radius * rng.uniform(0, 0.98), rng.unit_vector());  // inside
    // Near the line through the centre along d, at a random position along it (in front of,
    // straddling or behind the sphere, Figure 3.4).
    const Vec3 off = axpy(s.center, s.radius * rng.uniform(0, 1.2), rng.unit_vector());
    const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    return axpy(off, rng.uniform(-12, 12) / len, d);
}

}  // namespace lctest
