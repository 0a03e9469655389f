#pragma once
/// \file single_sphere.hpp
/// The chapter's SingleSphere tracer (Listing 3.14).
#include <scalar_ref/tracer.hpp>

namespace scalar_ref {

/// Red where the ray hits World::sphere, black elsewhere (not the background colour,
/// as in the book). A hit is recorded with object_id 0 and its t.
template <class Real>
class SingleSphere : public Tracer<Real> {
public:
    using Tracer<Real>::Tracer;
    using Tracer<Real>::trace_ray;

    /// Tests the ray against world_ptr->sphere only.
    [[nodiscard]] RGBColor trace_ray(const Ray<Real>& ray, ShadeRec<Real>& sr) const override {
        Real t = ref_infinity<Real>();
        if (!this->world_ptr->sphere.hit(ray, t, sr)) return black;
        sr.hit_an_object = true;
        sr.t = t;
        sr.object_id = 0;
        sr.color = red;
        return red;
    }
};

}  // namespace scalar_ref
