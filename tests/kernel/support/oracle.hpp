#pragma once
/// \file oracle.hpp
/// The scalar reference built from a built lanecast::Scene (its accessors, inputs rounded to
/// the kernel's precision T exactly as the kernel stores them), and the ambiguity band of
/// docs/design.md §7 inside which two correct implementations may disagree on the id.
#include <lanecast/lanecast.hpp>
#include <scalar_ref/scalar_ref.hpp>

#include <accuracy_bounds.hpp>

#include <memory>
#include <vector>

namespace lctest {

/// A world in Real whose inputs are the scene's values rounded to T first (the kernel's
/// float(value)); radius r is rounded to T, so r² is formed from T(r) by the reference too.
template <class Real, class T>
[[nodiscard]] std::unique_ptr<scalar_ref::World<Real>> make_ref_world(const lanecast::Scene& scene,
                                                                       lanecast::Quadratic q) {
    auto w = std::make_unique<scalar_ref::World<Real>>();
    auto in = [](double x) { return static_cast<Real>(static_cast<T>(x)); };
    auto point = [&](const lanecast::Vec3& v) { return scalar_ref::Point3D<Real>(in(v.x), in(v.y), in(v.z)); };
    for (int id = 0; id < int(scene.size()); ++id) {
        const lanecast::Color c = scene.color(id);
        const scalar_ref::RGBColor rgb(c.r, c.g, c.b);
        if (scene.is_sphere(id)) {
            const lanecast::SphereDesc s = scene.sphere(id);
            w->add_sphere(point(s.center), in(s.radius), rgb);
        } else {
            const lanecast::PlaneDesc p = scene.plane(id);
            w->add_plane(point(p.point), point(p.normal), rgb);
        }
    }
    w->set_quadratic(q == lanecast::Quadratic::stable ? scalar_ref::Quadratic::stable : scalar_ref::Quadratic::textbook);
    w->set_epsilon(in(scene.epsilon()));
    const lanecast::Color bg = scene.background();
    w->background_color = scalar_ref::RGBColor(bg.r, bg.g, bg.b);
    return w;
}

/// The reference's nearest hit for a ray given in T, evaluated in Real.
template <class Real, class T>
[[nodiscard]] lanecast::Hit<Real> ref_hit(const scalar_ref::World<Real>& w, const lanecast::Ray<T>& r) {
    const scalar_ref::Ray<Real> ray({Real(r.ox), Real(r.oy), Real(r.oz)}, {Real(r.dx), Real(r.dy), Real(r.dz)});
    const scalar_ref::ShadeRec<Real> sr = w.hit_bare_bones_objects(ray);
    return {sr.t, sr.object_id};
}

/// Relative width of every ambiguity band (docs/design.md §7).
inline constexpr double kBand = lanecast::bounds::kBand;

/// The reference for a scene whose kernel runs in T: the same-precision world, a double world
/// from the same T-rounded inputs, and the ambiguity band, evaluated in double:
/// - near-tangent: |Δ|/r² < 1e-4 for some sphere (Δ = r² − |f⊥|², the perpendicular form);
///   for the textbook formulation also |disc|/b² = aΔ/(f·d)² < 1e-4, because its b² − 4ac
///   carries an error of ~u·b² (far small spheres);
/// - near-tie: the two nearest accepted roots of different objects within relative 1e-4;
/// - origin within relative 1e-4 of a surface: |f·f − r²|/r² < 1e-4, or for a plane
///   |(a − o)·n| < 1e-4 |a − o|; grazing plane |d·n| < 1e-4 |d| (its t is ill-conditioned).
template <class T>
class Oracle {
public:
    Oracle(const lanecast::Scene& scene, lanecast::Quadratic q)
        : same_(make_ref_world<T, T>(scene, q)), wide_(make_ref_world<double, T>(scene, q)),
          textbook_(q == lanecast::Quadratic::textbook) {}

    /// The reference in the kernel's precision and formulation.
    [[nodiscard]] lanecast::Hit<T> same_precision(const lanecast::Ray<T>& r) const { return ref_hit(*same_, r); }
    /// The reference in double from the same T-rounded inputs.
    [[nodiscard]] lanecast::Hit<double> in_double(const lanecast::Ray<T>& r) const { return ref_hit(*wide_, r); }
    /// True if the ray lies in an ambiguity band (see the class comment).
    [[nodiscard]] bool ambiguous(const lanecast::Ray<T>& r) const;
    /// The double world (for the geometry of the winning object).
    [[nodiscard]] const scalar_ref::World<double>& wide() const { return *wide_; }

private:
    std::unique_ptr<scalar_ref::World<T>> same_;
    std::unique_ptr<scalar_ref::World<double>> wide_;
    bool textbook_;
};

/// Non-template core of Oracle::ambiguous (oracle.cpp).
[[nodiscard]] bool in_ambiguity_band(const scalar_ref::World<double>& w, const scalar_ref::Ray<double>& ray, bool textbook);

template <class T>
bool Oracle<T>::ambiguous(const lanecast::Ray<T>& r) const {
    return in_ambiguity_band(*wide_, scalar_ref::Ray<double>({r.ox, r.oy, r.oz}, {r.dx, r.dy, r.dz}), textbook_);
}

}  // namespace lctest
