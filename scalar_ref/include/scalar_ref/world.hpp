#pragma once
/// \file world.hpp
/// The chapter's World (Listings 3.7, 3.12, 3.15, 3.16): objects, view plane, tracer,
/// the nearest-hit loop, the render loop and the display step.
#include <scalar_ref/camera.hpp>
#include <scalar_ref/geometric_object.hpp>
#include <scalar_ref/multiple_objects.hpp>
#include <scalar_ref/plane.hpp>
#include <scalar_ref/render_output.hpp>
#include <scalar_ref/sphere.hpp>
#include <scalar_ref/view_plane.hpp>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

namespace scalar_ref {

/// A scene. Object ids are indices into `objects` (insertion order). Not copyable or
/// movable: tracers and shade records point to it.
template <class Real>
class World {
public:
    ViewPlane vp;                                                 ///< the view plane
    RGBColor background_color = black;                            ///< colour of a miss
    Sphere<Real> sphere;                                          ///< SingleSphere's sphere only
    std::unique_ptr<Tracer<Real>> tracer_ptr;                     ///< never null after construction
    std::vector<std::unique_ptr<GeometricObject<Real>>> objects;  ///< owned, id = index
    Real epsilon = static_cast<Real>(1e-6);  ///< accept t only if epsilon < t < +inf; the double 1e-6 in Real
    std::unique_ptr<Camera<Real>> camera_ptr;  ///< null: the chapter's orthographic view plane

    /// Empty world with the MultipleObjects tracer.
    World() : tracer_ptr(std::make_unique<MultipleObjects<Real>>(this)) {}
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    /// Sets the root-acceptance epsilon for every object (strict: epsilon < t).
    void set_epsilon(Real e) { epsilon = e; }
    /// Replaces the tracer (e.g. std::make_unique<SingleSphere<Real>>(&world)).
    void set_tracer(std::unique_ptr<Tracer<Real>> t) { tracer_ptr = std::move(t); }
    /// Uses `c` (e.g. a Pinhole, after compute_uvw) for render_scene; null restores the view plane.
    void set_camera(std::unique_ptr<Camera<Real>> c) { camera_ptr = std::move(c); }
    /// Appends an object; its id is the previous objects.size().
    void add_object(std::unique_ptr<GeometricObject<Real>> object_ptr) { objects.push_back(std::move(object_ptr)); }

    /// Appends Sphere(c, r, q) with colour `color`; returns it.
    Sphere<Real>& add_sphere(const Point3D<Real>& c, Real r, const RGBColor& color = white,
                             Quadratic q = Quadratic::stable) {
        auto s = std::make_unique<Sphere<Real>>(c, r, q);
        s->set_color(color);
        Sphere<Real>& ref = *s;
        add_object(std::move(s));
        return ref;
    }
    /// Appends Plane(p, n) (n used as given) with colour `color`; returns it.
    Plane<Real>& add_plane(const Point3D<Real>& p, const Normal<Real>& n, const RGBColor& color = white) {
        auto pl = std::make_unique<Plane<Real>>(p, n);
        pl->set_color(color);
        Plane<Real>& ref = *pl;
        add_object(std::move(pl));
        return ref;
    }
    /// Sets the formulation of `sphere` and of every Sphere in `objects`.
    void set_quadratic(Quadratic q) {
        sphere.set_quadratic(q);
        for (auto& o : objects)
            if (auto* s = dynamic_cast<Sphere<Real>*>(o.get())) s->set_quadratic(q);
    }

    /// Listing 3.16: the nearest accepted hit over all objects, with `t < tmin` so that on an
    /// exact tie the lower id wins. Records hit_an_object, color, t and object_id of the winner;
    /// normal and local_hit_point are those of the winner too (saved in the loop as in the
    /// book's later World::hit_objects, since each hit call overwrites them).
    [[nodiscard]] ShadeRec<Real> hit_bare_bones_objects(const Ray<Real>& ray) const {
        return hit_bare_bones_objects(ray, epsilon, ref_infinity<Real>());
    }

    /// The same loop with the interval t_lo < t < t_hi in place of epsilon < t < +inf
    /// (docs/design.md §14): the nearest accepted hit, ties to the lower id; a miss when a
    /// bound is NaN or t_lo >= t_hi.
    [[nodiscard]] ShadeRec<Real> hit_bare_bones_objects(const Ray<Real>& ray, Real t_lo, Real t_hi) const {
        ShadeRec<Real> sr(*this);
        Real t = ref_infinity<Real>();
        Real tmin = ref_infinity<Real>();
        Normal<Real> normal;
        Point3D<Real> local_hit_point;
        const int num_objects = static_cast<int>(objects.size());
        for (int j = 0; j < num_objects; j++)
            if (objects[j]->hit(ray, t_lo, t_hi, t, sr) && (t < tmin)) {
                sr.hit_an_object = true;
                tmin = t;
                sr.color = objects[j]->get_color();
                sr.object_id = j;
                normal = sr.normal;
                local_hit_point = sr.local_hit_point;
            }
        if (sr.hit_an_object) {
            sr.t = tmin;
            sr.normal = normal;
            sr.local_hit_point = local_hit_point;
        }
        return sr;
    }

    /// Occlusion (Suffern ch. 16's in_shadow loop over shadow_hit): whether any object is hit
    /// with t_lo < t < t_hi; stops at the first. Equals hit_bare_bones_objects(ray, t_lo, t_hi).t < t_hi.
    [[nodiscard]] bool shadow_hit_objects(const Ray<Real>& ray, Real t_lo, Real t_hi) const {
        Real t = ref_infinity<Real>();
        for (const auto& o : objects)
            if (o->shadow_hit(ray, t_lo, t_hi, t)) return true;
        return false;
    }
    /// Occlusion with the default interval epsilon < t < +inf.
    [[nodiscard]] bool shadow_hit_objects(const Ray<Real>& ray) const {
        return shadow_hit_objects(ray, epsilon, ref_infinity<Real>());
    }

    /// A render output of vp's size with every pixel a miss (black, bytes 0).
    [[nodiscard]] RenderOutput<Real> blank_output() const {
        RenderOutput<Real> out;
        out.hres = vp.hres;
        out.vres = vp.vres;
        const std::size_t n = static_cast<std::size_t>(vp.hres) * static_cast<std::size_t>(vp.vres);
        out.id.assign(n, -1);
        out.t.assign(n, ref_infinity<Real>());
        out.color.assign(n, black);
        out.rgb8.assign(3 * n, 0);
        return out;
    }

    /// Traces `ray` for pixel (r, c) and records its hit, colour and display bytes in `out`.
    void record_pixel(int r, int c, const Ray<Real>& ray, RenderOutput<Real>& out) const {
        ShadeRec<Real> sr(*this);
        const RGBColor pixel_color = tracer_ptr->trace_ray(ray, sr);
        const std::size_t i = out.index(r, c);
        out.id[i] = sr.object_id;
        out.t[i] = sr.t;
        out.color[i] = pixel_color;
        display_pixel(r, c, pixel_color, out);
    }

    /// Listing 3.12 with exactly hres columns: pixel (r, c) casts o = (x, y, zw), d = (0, 0, −1)
    /// with, in Real, x = s·((c − hres/2) + 0.5), y = s·((r − vres/2) + 0.5) (eq. 3.10).
    /// With a camera (set_camera), the camera renders instead (Camera::render_scene, ch. 8).
    /// Throws std::invalid_argument if hres or vres ≤ 0 or there is no tracer.
    [[nodiscard]] RenderOutput<Real> render_scene() const {
        if (camera_ptr) return camera_ptr->render_scene(*this);
        if (vp.hres <= 0 || vp.vres <= 0) throw std::invalid_argument("scalar_ref: hres and vres must be > 0");
        if (!tracer_ptr) throw std::invalid_argument("scalar_ref: World has no tracer");
        RenderOutput<Real> out = blank_output();
        const Real s = static_cast<Real>(vp.s);
        Ray<Real> ray;
        ray.d = Vector3D<Real>(Real(0), Real(0), Real(-1));
        for (int r = 0; r < vp.vres; r++)
            for (int c = 0; c < vp.hres; c++) {
                const Real x = s * ((Real(c) - Real(vp.hres) / Real(2)) + Real(0.5));
                const Real y = s * ((Real(r) - Real(vp.vres) / Real(2)) + Real(0.5));
                ray.o = Point3D<Real>(x, y, static_cast<Real>(vp.zw));
                record_pixel(r, c, ray, out);
            }
        return out;
    }

    /// Sec. 3.8 / the skeleton: tone map (vp.tone_map), gamma powc(inv_gamma) only when
    /// gamma ≠ 1, then (int)(255·c) per component (truncation), written to out.rgb8 at
    /// out.rgb8_offset(row, column). Precondition: colour components finite and ≥ 0.
    void display_pixel(int row, int column, const RGBColor& raw_color, RenderOutput<Real>& out) const {
        RGBColor mapped_color = tone_map(raw_color, vp.tone_map);
        if (vp.gamma != 1.0) mapped_color = mapped_color.powc(static_cast<float>(vp.inv_gamma));
        const std::size_t k = out.rgb8_offset(row, column);
        out.rgb8[k + 0] = static_cast<std::uint8_t>(static_cast<int>(mapped_color.r * 255));
        out.rgb8[k + 1] = static_cast<std::uint8_t>(static_cast<int>(mapped_color.g * 255));
        out.rgb8[k + 2] = static_cast<std::uint8_t>(static_cast<int>(mapped_color.b * 255));
    }
};

}  // namespace scalar_ref
