#pragma once
/// \file tracer.hpp
/// The chapter's Tracer base (Listing 3.13): what a ray becomes.
#include <scalar_ref/ray.hpp>
#include <scalar_ref/rgb_color.hpp>
#include <scalar_ref/shade_rec.hpp>

namespace scalar_ref {

/// Base tracer: every ray is black and a miss. Holds a (non-owning) world pointer.
/// Derived tracers override the two-argument trace_ray and add `using Tracer<Real>::trace_ray;`.
template <class Real>
class Tracer {
public:
    /// A tracer without a world (the book's default; only the base trace_ray may be called).
    Tracer() = default;
    /// A tracer for world `w_ptr` (the book's `new SingleSphere(this)`).
    explicit Tracer(const World<Real>* w_ptr) : world_ptr(w_ptr) {}
    virtual ~Tracer() = default;
    Tracer(const Tracer&) = delete;
    Tracer& operator=(const Tracer&) = delete;

    /// The book's signature: the colour of `ray` (needs a world).
    [[nodiscard]] RGBColor trace_ray(const Ray<Real>& ray) const {
        ShadeRec<Real> sr(*world_ptr);
        return trace_ray(ray, sr);
    }

    /// The colour of `ray`; also records the hit (t, object_id, …) in `sr`, which the
    /// caller constructs as a miss. Base version: black, `sr` left a miss.
    [[nodiscard]] virtual RGBColor trace_ray(const Ray<Real>& /*ray*/, ShadeRec<Real>& /*sr*/) const {
        return black;
    }

protected:
    const World<Real>* world_ptr = nullptr;  ///< the world traced (not owned)
};

}  // namespace scalar_ref
