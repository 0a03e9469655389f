#pragma once
/// \file multiple_objects.hpp
/// The chapter's MultipleObjects tracer (Listing 3.17), the default tracer of World.
#include <scalar_ref/tracer.hpp>

namespace scalar_ref {

/// The nearest object's colour, or the world's background colour on a miss.
template <class Real>
class MultipleObjects : public Tracer<Real> {
public:
    using Tracer<Real>::Tracer;
    using Tracer<Real>::trace_ray;

    /// sr = world_ptr->hit_bare_bones_objects(ray); colour of the winner or background.
    [[nodiscard]] RGBColor trace_ray(const Ray<Real>& ray, ShadeRec<Real>& sr) const override {
        sr = this->world_ptr->hit_bare_bones_objects(ray);
        return sr.hit_an_object ? sr.color : this->world_ptr->background_color;
    }
};

}  // namespace scalar_ref
