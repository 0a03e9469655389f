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

    /// If the ray hits the object at an accepted root (docs/design.md §5: sr.w.epsilon < t < +inf),
    /// returns true, writes the root to `tmin` and sr.normal / sr.local_hit_point for it,
    /// and nothing else. Otherwise returns false and writes nothing. `sr.w` must be a
    /// complete World (include <scalar_ref/world.hpp>).
    bool hit(const Ray<Real>& ray, Real& tmin, ShadeRec<Real>& sr) const {
        return hit(ray, sr.w.epsilon, ref_infinity<Real>(), tmin, sr);
    }

    /// The bounded query (docs/design.md §14): as above with the interval t_lo < t < t_hi in
    /// place of epsilon < t < +inf (a sphere: its smaller root if inside, else its larger).
    /// A NaN bound or t_lo >= t_hi accepts nothing. Writes `t` and sr's geometry on a hit only.
    virtual bool hit(const Ray<Real>& ray, Real t_lo, Real t_hi, Real& t, ShadeRec<Real>& sr) const = 0;

    /// Suffern ch. 16's shadow_hit with an interval: whether the ray hits the object with
    /// t_lo < t < t_hi (the same root rule as hit, so shadow_hit is true exactly when hit is);
    /// writes that root to `t` on a hit. No shading record is touched.
    virtual bool shadow_hit(const Ray<Real>& ray, Real t_lo, Real t_hi, Real& t) const = 0;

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

    /// The acceptance test of docs/design.md §5 / §14, strict on both sides: t_lo < t < t_hi.
    /// NaN (in t or a bound) fails the comparisons, so it is never a hit.
    [[nodiscard]] static bool accepted(Real t, Real t_lo, Real t_hi = ref_infinity<Real>()) {
        return t_lo < t && t < t_hi;
    }

    RGBColor color = white;  ///< flat colour (chapter 3 only)
};

}  // namespace scalar_ref
