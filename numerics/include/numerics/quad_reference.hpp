#pragma once
/// \file quad_reference.hpp
/// The error reference of docs/design.md §8: scalar_ref's World<__float128> with the stable
/// formulation, fed exactly the inputs the kernel sees in precision T — every centre,
/// radius, plane point and normal as the scene stores it (the double description rounded
/// to T; plane normals normalized in double by the scene, then rounded to T), every ray
/// component rounded to T, epsilon rounded to T — and only then widened to __float128.
/// What is left between the kernel and this reference is the kernel's arithmetic alone.
#include <numerics/case_set.hpp>
#include <numerics/root_geometry.hpp>

#include <vector>

namespace numerics {

/// The reference's nearest hit for one ray: +inf and −1 on a miss.
struct QuadAnswer {
    quad t;
    int id;
};

/// The reference answers for every ray of one case in precision T.
template <class T>
class QuadReference {
public:
    /// `scene` must have been built from `c` (any formulation or ISA): the reference reads
    /// the objects back through its accessors, as the kernel stored them. `c` must outlive
    /// the reference (source() refers to it).
    QuadReference(const Case& c, const lanecast::Scene& scene);

    /// The rays as T holds them (rays_in<T>(c)); answers()[i] belongs to rays()[i].
    [[nodiscard]] const std::vector<lanecast::Ray<T>>& rays() const noexcept { return rays_; }
    [[nodiscard]] const std::vector<QuadObject>& objects() const noexcept { return objects_; }
    [[nodiscard]] const std::vector<QuadAnswer>& answers() const noexcept { return answers_; }
    /// winners()[i]: the geometry of ray i against the object the reference hit (default
    /// for a miss), computed once here since every kernel variant is judged against it.
    [[nodiscard]] const std::vector<RootGeometry>& winners() const noexcept { return winners_; }
    /// The acceptance epsilon as T holds it, widened.
    [[nodiscard]] quad epsilon() const noexcept { return epsilon_; }
    /// The case the reference was built for.
    [[nodiscard]] const Case& source() const noexcept { return *case_; }

private:
    const Case* case_;
    std::vector<lanecast::Ray<T>> rays_;
    std::vector<QuadObject> objects_;
    std::vector<QuadAnswer> answers_;
    std::vector<RootGeometry> winners_;
    quad epsilon_ = 0;
};

/// A T-rounded ray widened to quad.
template <class T>
[[nodiscard]] QVec origin_of(const lanecast::Ray<T>& r) noexcept {
    return {quad(r.ox), quad(r.oy), quad(r.oz)};
}
template <class T>
[[nodiscard]] QVec direction_of(const lanecast::Ray<T>& r) noexcept {
    return {quad(r.dx), quad(r.dy), quad(r.dz)};
}

}  // namespace numerics
