// SceneBuilder: collects descriptions, validates them once, and freezes them into SoA arrays.
#include "render/display_map.hpp"
#include "common/object_id.hpp"
#include "scene/scene_impl.hpp"
#include "bvh/bvh_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

namespace lanecast {

// add() and reserve() never throw (§15, §17): an object that cannot be stored makes build()
// fail with out_of_memory; a reservation that cannot be met is a hint not taken.
SceneBuilder& SceneBuilder::add(const SphereDesc& s) {
    try {
        slot_.push_back(std::uint32_t(spheres_.size()));
        spheres_.push_back(s);
    } catch (const std::bad_alloc&) {
        add_failed_ = true;
    }
    return *this;
}
SceneBuilder& SceneBuilder::add(const PlaneDesc& p) {
    try {
        slot_.push_back(std::uint32_t(planes_.size()) | 0x80000000u);
        planes_.push_back(p);
    } catch (const std::bad_alloc&) {
        add_failed_ = true;
    }
    return *this;
}
SceneBuilder& SceneBuilder::epsilon(double e) { epsilon_ = e; return *this; }
SceneBuilder& SceneBuilder::quadratic(Quadratic q) { quadratic_ = q; return *this; }
SceneBuilder& SceneBuilder::background(Color c) { background_ = c; return *this; }
SceneBuilder& SceneBuilder::isa(Isa i) { isa_ = i; return *this; }
SceneBuilder& SceneBuilder::accel(Accel a) { accel_ = a; return *this; }
SceneBuilder& SceneBuilder::reserve(std::size_t n) {
    try {
        slot_.reserve(n), spheres_.reserve(n);
    } catch (const std::bad_alloc&) {
    } catch (const std::length_error&) {
    }
    return *this;
}

namespace {

// Largest magnitude whose square is finite in float: a float query squares coordinate
// differences and radii, so larger values would overflow silently (docs/design.md §3).
constexpr double kFloatSquareLimit = 1.8446742e19;  // ≈ sqrt(FLT_MAX)
// Object ids travel through float lanes as offset 32-bit patterns (object_id.hpp), double
// lanes as exact integers; both end at the largest int32.
constexpr std::size_t kFloatMaxObjects = std::size_t(detail::kMaxFloatId) + 1;
constexpr std::size_t kMaxObjects = std::size_t(0x7FFFFFFF);

bool finite3(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
double max_abs(const Vec3& v) { return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z))); }
bool valid_color(const Color& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && c.r >= 0 && c.g >= 0 && c.b >= 0;
}

// The first problem with an object: its code and message (code none when it is valid).
struct Problem {
    ErrorCode code = ErrorCode::none;
    std::string message;
};

std::string where(std::size_t id, bool sphere) {
    return "object " + std::to_string(id) + (sphere ? " (sphere): " : " (plane): ");
}

// The first problem with object `id`, or a Problem with code none if it is valid.
Problem check(std::size_t id, const SphereDesc& s, bool want_float) {
    if (!finite3(s.center)) return {ErrorCode::invalid_object, where(id, true) + "center: must be finite"};
    if (!std::isfinite(s.radius) || !(s.radius > 0)) return {ErrorCode::invalid_object, where(id, true) + "radius: must be finite and > 0"};
    if (!valid_color(s.color)) return {ErrorCode::invalid_object, where(id, true) + "color: components must be finite and >= 0"};
    if (want_float && (max_abs(s.center) + s.radius > kFloatSquareLimit))
        return {ErrorCode::beyond_float_range, where(id, true) + "center/radius: beyond 1.8e19, overflows float when squared (build for double only)"};
    return {};
}

Problem check(std::size_t id, const PlaneDesc& p, bool want_float) {
    if (!finite3(p.point)) return {ErrorCode::invalid_object, where(id, false) + "point: must be finite"};
    if (!finite3(p.normal) || !(max_abs(p.normal) > 0)) return {ErrorCode::invalid_object, where(id, false) + "normal: must be non-zero and finite"};
    if (!valid_color(p.color)) return {ErrorCode::invalid_object, where(id, false) + "color: components must be finite and >= 0"};
    if (want_float && max_abs(p.point) > kFloatSquareLimit)
        return {ErrorCode::beyond_float_range, where(id, false) + "point: beyond 1.8e19, overflows float when squared (build for double only)"};
    return {};
}

// Never-hit entries after the last sphere: the paired kernels read objects i and i + 1, and a
// BVH leaf reads whole vectors of up to 16 spheres from its first (traverse.hpp, bvh_traverse.hpp).
constexpr std::size_t kSpherePad = 17;

// The SoA arrays of one precision: sphere k is spheres[order[k]] (id order, or the BVH's
// leaf order), with id ids[order[k]]; planes in id order.
template <class T>
void fill(detail::SoaArrays<T>& a, const Scene::Impl& m, const std::vector<SphereDesc>& spheres,
          const std::vector<std::uint32_t>& order, const std::vector<std::uint32_t>& ids,
          const std::vector<std::uint32_t>& planes, T epsilon) {
    const T inf = std::numeric_limits<T>::infinity();
    for (auto* v : {&a.cx, &a.cy, &a.cz, &a.r, &a.r2, &a.sid}) v->reserve(order.size() + kSpherePad);
    for (auto* v : {&a.px, &a.py, &a.pz, &a.nx, &a.ny, &a.nz, &a.pid}) v->reserve(planes.size() + 1);
    for (const std::uint32_t k : order) {
        const SphereDesc& sd = spheres[k];
        const T r = T(sd.radius);
        a.cx.push_back(T(sd.center.x)), a.cy.push_back(T(sd.center.y)), a.cz.push_back(T(sd.center.z));
        a.r.push_back(r), a.r2.push_back(r * r), a.sid.push_back(detail::encode_id<T>(ids[k]));
    }
    for (const std::uint32_t id : planes) {
        const PlaneDesc& pd = m.plane(id);
        a.px.push_back(T(pd.point.x)), a.py.push_back(T(pd.point.y)), a.pz.push_back(T(pd.point.z));
        a.nx.push_back(T(pd.normal.x)), a.ny.push_back(T(pd.normal.y)), a.nz.push_back(T(pd.normal.z));
        a.pid.push_back(detail::encode_id<T>(id));
    }
    // Pad with objects that never hit (r² = −inf; a zero normal gives 0/0): spheres by
    // kSpherePad, planes to an even count (the paired kernels read planes i and i + 1).
    for (std::size_t k = 0; k < kSpherePad; ++k) {
        a.cx.push_back(0), a.cy.push_back(0), a.cz.push_back(0), a.r.push_back(0), a.r2.push_back(-inf);
        a.sid.push_back(detail::encode_id<T>(-1));
    }
    if (a.px.size() % 2 != 0) {
        a.px.push_back(0), a.py.push_back(0), a.pz.push_back(0), a.nx.push_back(0), a.ny.push_back(0), a.nz.push_back(0);
        a.pid.push_back(detail::encode_id<T>(-1));
    }
    a.view = {{a.cx.data(), a.cy.data(), a.cz.data(), a.r.data(), a.r2.data(), a.sid.data(), order.size()},
              {a.px.data(), a.py.data(), a.pz.data(), a.nx.data(), a.ny.data(), a.nz.data(), a.pid.data(), planes.size()},
              epsilon};
}

}  // namespace

// A function-try-block: std::bad_alloc anywhere in the build becomes a failure (§15, §17).
Expected<Scene> SceneBuilder::build(Precisions p) const try {
    const bool want_float = p != Precisions::double_only;
    if (add_failed_) return Expected<Scene>::failure(ErrorCode::out_of_memory, "scene: out of memory while adding objects");
    if (!std::isfinite(epsilon_) || epsilon_ < 0) return Expected<Scene>::failure(ErrorCode::invalid_argument, "epsilon: must be finite and >= 0");
    if (!valid_color(background_)) return Expected<Scene>::failure(ErrorCode::invalid_argument, "background: components must be finite and >= 0");
    if (slot_.size() > kMaxObjects)
        return Expected<Scene>::failure(ErrorCode::too_many_objects, "objects: more than 2^31 - 1 objects (ids are 32-bit)");
    if (want_float && slot_.size() > kFloatMaxObjects)
        return Expected<Scene>::failure(ErrorCode::too_many_objects, "objects: more than 2^31 - 2^24 objects cannot be answered in float (build for double only)");
    auto isa = detail::resolve_isa(isa_);
    if (!isa) return Expected<Scene>::failure(isa.code(), isa.error());

    for (std::size_t id = 0; id < slot_.size(); ++id) {
        const std::uint32_t k = slot_[id];
        const Problem err = (k & 0x80000000u) == 0 ? check(id, spheres_[k], want_float)
                                                   : check(id, planes_[k & 0x7FFFFFFFu], want_float);
        if (err.code != ErrorCode::none) return Expected<Scene>::failure(err.code, err.message);
    }
    auto impl = std::make_shared<Scene::Impl>();
    impl->slot = slot_;
    impl->plane_desc = planes_;
    for (PlaneDesc& plane : impl->plane_desc) {
        // Scale by the largest component first so that |n|² cannot overflow or underflow.
        const double m = max_abs(plane.normal);
        const Vec3 n{plane.normal.x / m, plane.normal.y / m, plane.normal.z / m};
        const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
        plane.normal = {n.x / len, n.y / len, n.z / len};
    }
    impl->spheres = spheres_.size(), impl->planes = impl->plane_desc.size();
    impl->background = background_;
    impl->palette.reserve(impl->size() + 1);
    impl->palette.push_back(background_);
    for (const std::uint32_t k : slot_)
        impl->palette.push_back((k & 0x80000000u) == 0 ? spheres_[k].color : planes_[k & 0x7FFFFFFFu].color);
    impl->palette8 = detail::display_palette(impl->palette, 1.0, ToneMap::max_to_one);
    impl->epsilon = epsilon_;
    impl->quadratic = quadratic_;
    impl->isa = isa.value();
    impl->has_float = want_float;
    impl->has_double = p != Precisions::float_only;
    impl->variant = (impl->spheres ? detail::kSpheres : 0u) | (impl->planes ? detail::kPlanes : 0u) |
                    (quadratic_ == Quadratic::textbook ? detail::kTextbook : 0u);
    impl->kernels = detail::kernels_for_isa(impl->isa);
    // ids[k]: the object id of spheres_[k]; planes: their ids in id order.
    std::vector<std::uint32_t> ids(impl->spheres), planes;
    planes.reserve(impl->planes);
    for (std::size_t id = 0; id < impl->size(); ++id) {
        const std::uint32_t k = slot_[id];
        if ((k & 0x80000000u) == 0) ids[k] = std::uint32_t(id); else planes.push_back(std::uint32_t(id));
    }
    std::vector<std::uint32_t> order;
    const bool bvh = accel_ == Accel::bvh || (accel_ == Accel::automatic && impl->spheres >= detail::kBvhCrossover);
    if (bvh && !spheres_.empty()) {
        order = detail::build_scene_bvh(spheres_, impl->kernels.f32.lanes, impl->bvh);
        impl->accel = Accel::bvh, impl->accel_forced = accel_ == Accel::bvh;
    } else {
        order.resize(impl->spheres);
        for (std::size_t k = 0; k < order.size(); ++k) order[k] = std::uint32_t(k);
    }
    for (std::size_t pos = 0; pos < order.size(); ++pos) impl->slot[ids[order[pos]]] = std::uint32_t(pos);
    if (impl->has_float) fill(impl->f32, *impl, spheres_, order, ids, planes, float(epsilon_));
    if (impl->has_double) fill(impl->f64, *impl, spheres_, order, ids, planes, epsilon_);
    if (impl->accel == Accel::bvh) impl->f32.view.bvh = impl->f64.view.bvh = &impl->bvh;
    return Scene(std::move(impl));
} catch (const std::bad_alloc&) {
    return Expected<Scene>::failure(ErrorCode::out_of_memory, "scene: out of memory while building");
} catch (const std::length_error&) {
    return Expected<Scene>::failure(ErrorCode::out_of_memory, "scene: too large to allocate");
}

}  // namespace lanecast
