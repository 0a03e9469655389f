#pragma once
/// \file shade_rec.hpp
/// The chapter's ShadeRec (Listing 3.3) plus the nearest t and the object id, which the
/// equivalence tests compare with the kernel's per-lane results.
#include <scalar_ref/ref_math.hpp>
#include <scalar_ref/rgb_color.hpp>
#include <scalar_ref/vector3d.hpp>

namespace scalar_ref {

template <class Real>
class World;

/// What a ray's hit query found. A miss has hit_an_object = false, t = +inf, object_id = −1.
/// After World::hit_bare_bones_objects, normal and local_hit_point belong to the winner.
template <class Real>
struct ShadeRec {
    bool hit_an_object = false;        ///< did the ray hit an object?
    Point3D<Real> local_hit_point;     ///< world coordinates of the hit point, o + t d
    Normal<Real> normal;               ///< normal at the hit point (sphere: (f + t d)/r; plane: as given)
    RGBColor color = black;            ///< colour of the object hit (chapter 3 only)
    Real t = ref_infinity<Real>();     ///< ray parameter of the nearest accepted hit, +inf on a miss
    int object_id = -1;                ///< index of the winner in World::objects, −1 on a miss
    const World<Real>& w;              ///< the world (its epsilon is read by the hit functions)

    /// A miss record bound to world `wr`.
    explicit ShadeRec(const World<Real>& wr) : w(wr) {}
    /// Copy (binds the same world).
    ShadeRec(const ShadeRec&) = default;
    /// Copies every field except `w`, which keeps referring to this record's world
    /// (the book declares this operator; both records belong to one world in practice).
    ShadeRec& operator=(const ShadeRec& rhs) {
        hit_an_object = rhs.hit_an_object;
        local_hit_point = rhs.local_hit_point;
        normal = rhs.normal;
        color = rhs.color;
        t = rhs.t;
        object_id = rhs.object_id;
        return *this;
    }
};

}  // namespace scalar_ref
