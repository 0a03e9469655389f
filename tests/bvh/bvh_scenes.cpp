#include "bvh_scenes.hpp"

#include <cmath>
#include <limits>

namespace lctest {

std::vector<ObjectDesc> bvh_objects(Rng& rng, int spheres, int planes) {
    std::vector<ObjectDesc> out;
    for (int i = 0; i < spheres; ++i) {
        const int kind = rng.below(10);
        if (kind == 0 && !out.empty()) {
            out.push_back(out[std::size_t(rng.below(int(out.size())))]);  // exact duplicate (or a plane)
        } else if (kind == 1 && !out.empty() && out.back().is_sphere) {
            const auto& s = out.back().sphere;  // nested inside the previous sphere
            out.push_back(sphere(s.center, s.radius * rng.uniform(0.1, 0.9)));
        } else if (kind == 2) {
            out.push_back(sphere(rng.in_cube(1e7), rng.log_uniform(1, 1e4)));  // far away
        } else {
            out.push_back(sphere(rng.in_cube(50), rng.log_uniform(1e-3, 1e3) * 0.01));  // six decades
        }
    }
    for (int i = 0; i < planes; ++i) {
        const auto at = out.begin() + rng.below(int(out.size()) + 1);
        out.insert(at, plane(rng.in_cube(60), rng.unit_vector()));
    }
    return out;
}

lanecast::Ray<double> bvh_ray(Rng& rng, const std::vector<ObjectDesc>& objects) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const int kind = rng.below(20);
    if (kind == 0) return {nan, 0, 0, 1, 0, 0};
    if (kind == 1) return {0, 0, 0, 0, 0, 0};
    if (kind == 2) return {0, 0, 0, inf, 1, 0};
    const ObjectDesc& o = objects[std::size_t(rng.below(int(objects.size())))];
    const lanecast::Vec3 c = o.is_sphere ? o.sphere.center : o.plane.point;
    const double r = o.is_sphere ? o.sphere.radius : 1.0;
    lanecast::Vec3 org = rng.in_cube(80);
    if (kind < 6) org = {c.x + rng.uniform(-0.5, 0.5) * r, c.y + rng.uniform(-0.5, 0.5) * r, c.z + rng.uniform(-0.5, 0.5) * r};
    lanecast::Vec3 target = c;
    if (rng.chance(0.3)) {  // graze the silhouette: aim at a point about r off the centre
        const lanecast::Vec3 u = rng.unit_vector();
        const double k = r * rng.uniform(0.999, 1.001);
        target = {c.x + k * u.x, c.y + k * u.y, c.z + k * u.z};
    }
    lanecast::Vec3 d{target.x - org.x, target.y - org.y, target.z - org.z};
    if (kind >= 16) d = rng.unit_vector();
    const double len = rng.log_uniform(1e-2, 1e2) / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z + 1e-300);
    d = {d.x * len, d.y * len, d.z * len};
    if (rng.chance(0.2)) d.x = rng.chance(0.5) ? 0.0 : -0.0;
    if (rng.chance(0.1)) d.y = rng.chance(0.5) ? 0.0 : -0.0;
    if (rng.chance(0.1)) org.x = target.x;  // origin on a box plane when d.x = 0 (0·inf in the slab)
    return {org.x, org.y, org.z, d.x, d.y, d.z};
}

template <class T>
lanecast::Interval<T> bvh_interval(Rng& rng, T t_hit, T epsilon) {
    const T inf = std::numeric_limits<T>::infinity();
    switch (rng.below(10)) {
        case 0: return {epsilon, t_hit};            // tmax exactly at the root: strict, a miss
        case 1: return {t_hit, inf};                // tmin exactly at the root
        case 2: return {epsilon, T(0)};             // tmax = 0
        case 3: return {T(5), T(5)};                // tmin >= tmax
        case 4: return {std::numeric_limits<T>::quiet_NaN(), inf};
        case 5: return {-inf, std::numeric_limits<T>::max()};
        case 6: return {T(rng.uniform(-10, 10)), T(rng.uniform(0, 200))};
        default: return {epsilon, inf};
    }
}
template lanecast::Interval<float> bvh_interval(Rng&, float, float);
template lanecast::Interval<double> bvh_interval(Rng&, double, double);

ScenePair build_pair(const std::vector<ObjectDesc>& objects, const Config& c) {
    lanecast::SceneBuilder b = builder_for(objects, c);
    auto brute = lanecast::SceneBuilder(b).accel(lanecast::Accel::none).build();
    auto bvh = lanecast::SceneBuilder(b).accel(lanecast::Accel::bvh).build();
    EXPECT_TRUE(brute && bvh);
    return {*brute, *bvh};
}

}  // namespace lctest
