#include "kernel_reference.hpp"

#include <accuracy_bounds.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

namespace lanecast_fuzz {
namespace {

using L = long double;
using lanecast::bounds::kBand;

/// Sphere t bound: the suites' scale-normalized bound, |Δt|·|d| ≤ K·u·(|o| + |c| + r)
/// (tests/bounds/accuracy_bounds.hpp), applied to both precisions with T's u.
/// Plane t bound, in the same spirit: |Δt|·|d·n| ≤ kPlane·u·(|a| + |o| + |t|·|d|)·|n|, the
/// rounding of (a − o)·n and of d·n (about 8 roundings) with 8× to spare. Both bounds also
/// allow K subnormal steps of T (gradual underflow is an absolute error, not a relative one)
/// in t and in the terms t is divided from: (a − o)·n by d·n, f·d by d·d.
constexpr L kPlane = 64;
/// Near-tangent band in distance from the surface: the solves may accept or reject rays that
/// pass within K·u·(|f| + r) of the sphere (textbook: K·u·|f|²/r; docs/design.md §12, the
/// BVH pad); with S ≥ |f| and K = 64.
constexpr L kTangent = 64;

L norm3(L x, L y, L z) { return std::sqrt(x * x + y * y + z * z); }

/// Per-object facts about one ray: its roots, the t bound, whether it is in a band.
struct Facts {
    L roots[2];
    int n_roots = 0;
    L err = 0;
    L tangent_t = 0;       ///< where a near-tangent ray touches (the sphere is in a band)
    bool band = false;     ///< near-tangent or grazing: accepted or not depending on rounding
    bool imprecise = false;  ///< textbook with b² − 4ac cancelling (aΔ < kBand·b′²): no t bound holds
    bool on_surface = false;  ///< the origin is on the object
};

}  // namespace

template <class T>
Reference Reference::of(const lanecast::Scene& scene) {
    Reference ref;
    ref.world_ = std::make_shared<scalar_ref::World<L>>();
    ref.textbook_ = scene.quadratic() == lanecast::Quadratic::textbook;
    ref.u_ = L(std::numeric_limits<T>::epsilon()) / 2;
    ref.range_ = std::sqrt(L(std::numeric_limits<T>::max())) / 1024;
    ref.tiny_ = L(std::numeric_limits<T>::denorm_min());
    for (int id = 0; id < int(scene.size()); ++id) {
        Object o{};
        o.sphere = scene.is_sphere(id);
        if (o.sphere) {
            const auto s = scene.sphere(id);
            o.x = L(T(s.center.x)), o.y = L(T(s.center.y)), o.z = L(T(s.center.z)), o.r = L(T(s.radius));
            ref.world_->add_sphere({o.x, o.y, o.z}, o.r);
        } else {
            const auto p = scene.plane(id);
            o.x = L(T(p.point.x)), o.y = L(T(p.point.y)), o.z = L(T(p.point.z));
            o.nx = L(T(p.normal.x)), o.ny = L(T(p.normal.y)), o.nz = L(T(p.normal.z));
            ref.world_->add_plane({o.x, o.y, o.z}, {o.nx, o.ny, o.nz});
        }
        ref.objects_.push_back(o);
    }
    ref.world_->set_quadratic(ref.textbook_ ? scalar_ref::Quadratic::textbook : scalar_ref::Quadratic::stable);
    return ref;
}

std::string Reference::mismatch(const Answer& a) const {
    const auto& q = a.asked;
    const L ox = q.ox, oy = q.oy, oz = q.oz, dx = q.dx, dy = q.dy, dz = q.dz, lo = a.lo, hi = a.hi;
    const L on = norm3(ox, oy, oz), dn = norm3(dx, dy, dz);
    if (!(on < range_) || !(dn < range_) || !(dn * dn > L(std::numeric_limits<float>::min()) * (1 << 20)) || !(lo < hi))
        return {};
    const L kt = textbook_ ? lanecast::bounds::kMaxNormalizedTextbook : lanecast::bounds::kMaxNormalizedStable;
    std::vector<Facts> facts(objects_.size());
    for (std::size_t j = 0; j < objects_.size(); ++j) {
        const Object& o = objects_[j];
        Facts& f = facts[j];
        if (o.sphere) {
            const L fx = ox - o.x, fy = oy - o.y, fz = oz - o.z, r = o.r;
            const L s = on + norm3(o.x, o.y, o.z) + r;
            if (!(s * (dn + 1) < range_) || !(r * r > L(std::numeric_limits<float>::min()) * (1 << 20))) return {};
            const L aa = dn * dn, b = -(fx * dx + fy * dy + fz * dz), tc = b / aa;
            const L l = norm3(fx + tc * dx, fy + tc * dy, fz + tc * dz), delta = r * r - l * l;
            f.err = kt * (u_ * s / dn + tiny_ * (1 + 1 / dn + 1 / aa));
            const L pass = kTangent * u_ * (s + (textbook_ ? s * s / r : 0));
            f.band = std::fabs(l - r) <= pass || std::fabs(delta) < kBand * r * r;
            f.imprecise = textbook_ && std::fabs(aa * delta) < kBand * b * b;
            f.on_surface = std::fabs(fx * fx + fy * fy + fz * fz - r * r) < kBand * r * r;
            f.tangent_t = tc;
            if (delta >= 0) f.roots[0] = tc - std::sqrt(delta / aa), f.roots[1] = tc + std::sqrt(delta / aa), f.n_roots = 2;
        } else {
            const L nn = norm3(o.nx, o.ny, o.nz), an = norm3(o.x, o.y, o.z);
            const L den = dx * o.nx + dy * o.ny + dz * o.nz;
            const L num = (o.x - ox) * o.nx + (o.y - oy) * o.ny + (o.z - oz) * o.nz;
            if (!((an + on) * (nn + 1) < range_)) return {};
            f.band = std::fabs(den) < kBand * dn * nn;
            f.on_surface = std::fabs(num) < kBand * norm3(o.x - ox, o.y - oy, o.z - oz) * nn;
            if (f.band || f.on_surface) continue;
            f.roots[0] = num / den, f.n_roots = 1;
            f.err = kPlane * ((u_ * (an + on + std::fabs(f.roots[0]) * dn) * nn + tiny_) / std::fabs(den) + tiny_);
        }
    }
    // The reference's nearest accepted root, ties to the lower id (hit_bare_bones_objects).
    int best = -1;
    L best_t = std::numeric_limits<L>::infinity();
    std::vector<L> accepted(objects_.size(), std::numeric_limits<L>::quiet_NaN());
    for (std::size_t j = 0; j < objects_.size(); ++j) {
        L t = 0;
        if (!world_->objects[j]->shadow_hit(scalar_ref::Ray<L>({ox, oy, oz}, {dx, dy, dz}), lo, hi, t)) continue;
        accepted[j] = t;
        if (t < best_t) best_t = t, best = int(j);
    }
    const L best_err = best >= 0 ? facts[std::size_t(best)].err : 0;
    for (std::size_t j = 0; j < objects_.size(); ++j) {
        const Facts& f = facts[j];
        if (f.on_surface || (f.imprecise && (int(j) == best || int(j) == a.id))) return {};
        if (f.band) {
            const L reach = objects_[j].sphere ? 0.01L * objects_[j].r / dn + f.err : std::numeric_limits<L>::infinity();
            if (!objects_[j].sphere || (f.tangent_t + reach > lo && f.tangent_t - reach < best_t + best_err)) return {};
        }
        for (int k = 0; k < f.n_roots; ++k)
            if (std::fabs(f.roots[k] - lo) <= f.err || std::fabs(f.roots[k] - hi) <= f.err) return {};
        if (int(j) != best && std::fabs(accepted[j] - best_t) <= f.err + best_err) return {};
    }
    char buf[200];
    if (a.id != best) {
        std::snprintf(buf, sizeof buf, "id %d t %a, reference id %d t %La", int(a.id), a.t, best, best_t);
        return buf;
    }
    if (best >= 0 && !(std::fabs(L(a.t) - best_t) <= best_err)) {
        std::snprintf(buf, sizeof buf, "t %a, reference t %La: |dt| %Lg > bound %Lg (id %d)", a.t, best_t,
                      std::fabs(L(a.t) - best_t), best_err, int(a.id));
        return buf;
    }
    return {};
}

template Reference Reference::of<float>(const lanecast::Scene&);
template Reference Reference::of<double>(const lanecast::Scene&);

}  // namespace lanecast_fuzz
