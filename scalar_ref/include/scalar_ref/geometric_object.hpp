#pragma once
/// \file geometric_object.hpp
/// The chapter's GeometricObject (Listing 3.2): a flat colour and a virtual hit function.
#include <scalar_ref/ray.hpp>
#include <scalar_ref/ref_math.hpp>
#include <scalar_ref/rgb_color.hpp>
#include <scalar_ref/shade_rec.hpp>

namespace scalar_ref {

/// Base of every object. The default colour is white, as in lanecast's SceneBuilder.
template <class Real>
class GeometricObject {
public:
    virtual ~GeometricObject() = default;

    /// If the ray hits the object at an accepted root (DESIGN.md §5: sr.w.epsilon < t < +inf),
    /// returns true, writes the root to `tmin` and sr.normal / sr.local_hit_point for it,
    /// and nothing else. Otherwise returns false and writes nothing. `sr.w` must be a
    /// complete World (include <scalar_ref/world.hpp>).
    virtual bool hit(const Ray<Real>& ray, Real& tmin, ShadeRec<Real>& sr) const = 0;

    /// The object's flat colour.
    [[nodiscard]] RGBColor get_color() const { return color; }
    /// Sets the object's flat colour.
    void set_color(const RGBColor& c) { color = c; }
    /// Sets the object's flat colour from components.
    void set_color(float r, float g, float b) { color = RGBColor(r, g, b); }

protected:
    GeometricObject() = default;
    GeometricObject(const GeometricObject&) = default;
    GeometricObject& operator=(const GeometricObject&) = default;

    /// The acceptance test of DESIGN.md §5, strict on both sides: epsilon < t < +inf.
    /// NaN fails both comparisons, so a NaN root is never a hit.
    [[nodiscard]] static bool accepted(Real t, Real epsilon) {
        return epsilon < t && t < ref_infinity<Real>();
    }

    RGBColor color = white;  ///< flat colour (chapter 3 only)
};

}  // namespace scalar_ref
