// scalar_ref_selftest, camera and bounded-query cases: the Pinhole camera (Suffern ch. 8) with
// exact expectations, and hit / shadow_hit / World occlusion with per-ray intervals
// (docs/design.md §14: tmin < t < tmax, strict; NaN bounds or tmin >= tmax accept nothing).
#include "selftest_check.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace selftest {
namespace {

using scalar_ref::Quadratic;

template <class Real>
bool throws(scalar_ref::Pinhole<Real>& cam) {
    try {
        cam.compute_uvw();
    } catch (const std::invalid_argument&) {
        return true;
    }
    return false;
}

template <class Real>
void pinhole_cases(Quadratic q) {
    const std::string name = std::string(type_name<Real>()) + "/" + quad_name(q) + ": pinhole ";
    scalar_ref::Pinhole<Real> cam;
    cam.compute_uvw();
    check(cam.get_u() == scalar_ref::Vector3D<Real>(1, 0, 0) && cam.get_v() == scalar_ref::Vector3D<Real>(0, 1, 0) &&
              cam.get_w() == scalar_ref::Vector3D<Real>(0, 0, 1),
          name + "default frame is the axes");
    check(cam.ray_direction(0, 0) == scalar_ref::Vector3D<Real>(0, 0, -1), name + "centre direction is -w");
    // x u + y v − d w for (x, y, d) = (300, 0, 400): (300, 0, −400)/500.
    const auto off = cam.ray_direction(300, 0);
    check(std::fabs(double(off.x) - 0.6) < 1e-7 && off.y == Real(0) && std::fabs(double(off.z) + 0.8) < 1e-7,
          name + "off-centre direction");

    scalar_ref::Pinhole<Real> same;
    same.set_eye({1, 2, 3});
    same.set_lookat({1, 2, 3});
    check(throws(same), name + "eye = lookat refused");
    scalar_ref::Pinhole<Real> parallel;
    parallel.set_up_vector({0, 0, 7});
    check(throws(parallel), name + "up parallel to w refused");
    scalar_ref::Pinhole<Real> zero_up;
    zero_up.set_up_vector({0, 0, 0});
    check(throws(zero_up), name + "zero up refused");

    // One pixel, the centre ray: t = |e − c| − r exactly (500 − 85, both formulations).
    scalar_ref::World<Real> w;
    w.add_sphere({0, 0, 0}, 85, scalar_ref::red, q);
    w.vp.set_hres(1);
    w.vp.set_vres(1);
    auto pin = std::make_unique<scalar_ref::Pinhole<Real>>();
    pin->compute_uvw();
    w.set_camera(std::move(pin));
    const auto out = w.render_scene();
    check(out.id[0] == 0 && out.t[0] == Real(415) && out.rgb8[0] == 255, name + "centre pixel hits at t = 415");

    // Zoom 4 on a 4-pixel row: pixel 0's x = (s/4)(0 − 2 + 0.5) = −0.375, so the ray is
    // normalized (−0.375, 0, −400) and passes ≈ 0.469 from the centre of a sphere of radius 0.48.
    scalar_ref::World<Real> z;
    z.add_sphere({0, 0, 0}, Real(0.48), scalar_ref::red, q);
    z.vp.set_hres(4);
    z.vp.set_vres(1);
    auto zoomed = std::make_unique<scalar_ref::Pinhole<Real>>();
    zoomed->set_zoom(4);
    zoomed->compute_uvw();
    z.set_camera(std::move(zoomed));
    const auto zo = z.render_scene();
    check(zo.id[0] == 0 && zo.id[1] == 0 && zo.id[2] == 0 && zo.id[3] == 0, name + "zoom 4 brings the small sphere into every pixel");
    // Without the camera the view plane renders: its origins x = ±0.5, ±1.5 all pass beside it.
    z.set_camera(nullptr);
    const auto ortho = z.render_scene();
    check(ortho.id[0] == -1 && ortho.id[1] == -1 && ortho.id[2] == -1 && ortho.id[3] == -1,
          name + "without a camera the view plane renders (orthographic)");
}

template <class Real>
void interval_cases(Quadratic q) {
    const std::string name = std::string(type_name<Real>()) + "/" + quad_name(q) + ": interval ";
    const Real nan = std::numeric_limits<double>::quiet_NaN();
    const Real inf = scalar_ref::ref_infinity<Real>();
    scalar_ref::World<Real> w;
    w.add_sphere({0, 0, 0}, 2, scalar_ref::white, q);  // roots 3 and 7 along the ray below
    w.add_plane({0, 0, -6}, {0, 0, 1});                // t = 11
    const scalar_ref::Ray<Real> ray({0, 0, 5}, {0, 0, -1});
    struct Want {
        Real lo, hi;
        int id;
        Real t;
        const char* what;
    };
    const Want wants[] = {
        {0, inf, 0, 3, "default-like interval: the near root"},
        {3, inf, 0, 7, "tmin = near root (strict): the far root"},
        {3, 7, -1, inf, "tmin, tmax at both roots (strict): nothing of the sphere, plane beyond"},
        {0, 3, -1, inf, "tmax = near root (strict): a miss"},
        {2, Real(3.5), 0, 3, "near root inside"},
        {4, 8, 0, 7, "far root inside"},
        {7, 11, -1, inf, "between far root and plane, both strict"},
        {7, 12, 1, 11, "the plane"},
        {0, 0, -1, inf, "tmax = 0"},
        {5, 5, -1, inf, "tmin = tmax"},
        {8, 4, -1, inf, "tmin > tmax"},
        {nan, inf, -1, inf, "NaN tmin"},
        {0, nan, -1, inf, "NaN tmax"},
        {-inf, Real(1e30), 0, 3, "huge tmax, tmin = -inf"},
    };
    for (const Want& k : wants) {
        const auto sr = w.hit_bare_bones_objects(ray, k.lo, k.hi);
        check(sr.object_id == k.id && (k.id < 0 ? !(sr.t < inf) : sr.t == k.t),
              name + k.what + ": got id " + std::to_string(sr.object_id) + " t " + str(sr.t));
        const bool occluded = w.shadow_hit_objects(ray, k.lo, k.hi);
        check(occluded == (k.id >= 0), name + k.what + ": occlusion");
        Real t = -1;
        const bool sphere_hit = w.objects[0]->shadow_hit(ray, k.lo, k.hi, t);
        scalar_ref::ShadeRec<Real> sr2(w);
        Real t2 = -1;
        check(sphere_hit == w.objects[0]->hit(ray, k.lo, k.hi, t2, sr2) && (!sphere_hit || t == t2),
              name + k.what + ": shadow_hit agrees with hit");
    }
    // The unbounded query is the interval (epsilon, +inf).
    const auto sr = w.hit_bare_bones_objects(ray);
    check(sr.object_id == 0 && sr.t == 3 && w.shadow_hit_objects(ray), name + "unbounded query");
}

}  // namespace

void run_camera_cases() {
    for (const Quadratic q : {Quadratic::stable, Quadratic::textbook}) {
        pinhole_cases<float>(q), interval_cases<float>(q);
        pinhole_cases<double>(q), interval_cases<double>(q);
        pinhole_cases<long double>(q), interval_cases<long double>(q);
        pinhole_cases<__float128>(q), interval_cases<__float128>(q);
    }
}

}  // namespace selftest
