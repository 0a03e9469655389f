// Builds scalar_ref's World<__float128> from a scene's stored (T-rounded) values and answers
// every ray of a case with hit_bare_bones_objects, the chapter's nearest-hit loop.
#include <numerics/paths.hpp>
#include <numerics/quad_reference.hpp>

#include <scalar_ref/world.hpp>

namespace numerics {
namespace {

template <class T>
quad in_t(double v) noexcept {
    return quad(T(v));
}

template <class T>
QVec in_t(const lanecast::Vec3& v) noexcept {
    return {in_t<T>(v.x), in_t<T>(v.y), in_t<T>(v.z)};
}

}  // namespace

template <class T>
QuadReference<T>::QuadReference(const Case& c, const lanecast::Scene& scene)
    : case_(&c), rays_(rays_in<T>(c)), epsilon_(in_t<T>(scene.epsilon())) {
    scalar_ref::World<quad> world;
    world.set_epsilon(epsilon_);
    for (int id = 0; id < int(scene.size()); ++id) {
        QuadObject o;
        o.is_sphere = scene.is_sphere(id);
        if (o.is_sphere) {
            const lanecast::SphereDesc s = scene.sphere(id);
            o.c = in_t<T>(s.center), o.r = in_t<T>(s.radius);
            world.add_sphere(o.c, o.r, scalar_ref::white, scalar_ref::Quadratic::stable);
        } else {
            const lanecast::PlaneDesc p = scene.plane(id);  // normal already normalized in double
            o.a = in_t<T>(p.point), o.n = in_t<T>(p.normal);
            world.add_plane(o.a, o.n);
        }
        objects_.push_back(o);
    }
    world.set_quadratic(scalar_ref::Quadratic::stable);
    answers_.reserve(rays_.size());
    winners_.reserve(rays_.size());
    for (const lanecast::Ray<T>& r : rays_) {
        const QVec o = origin_of(r), d = direction_of(r);
        const scalar_ref::ShadeRec<quad> sr = world.hit_bare_bones_objects({o, d});
        answers_.push_back({sr.t, sr.object_id});
        winners_.push_back(sr.object_id >= 0 ? measure<T>(objects_[std::size_t(sr.object_id)], o, d, epsilon_)
                                             : RootGeometry{});
    }
}

template class QuadReference<float>;
template class QuadReference<double>;

}  // namespace numerics
