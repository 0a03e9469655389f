// judge(): one kernel answer against the quad reference (the metrics of docs/design.md §8).
#include <numerics/verdict.hpp>

#include "quad_math.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace numerics {


const char* hard_name(int k) noexcept {
    static constexpr const char* kNames[kHardKinds] = {"nonfinite-hit", "behind-epsilon", "exit-root",
                                                      "invalid-ray-hit", "malformed"};
    return k >= 0 && k < kHardKinds ? kNames[k] : "?";
}

namespace {

// Position of x in the ordered sequence of T values (−0 and +0 both 0).
template <class T>
std::int64_t ordinal(T x) noexcept {
    using Bits = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
    const Bits b = std::bit_cast<Bits>(x);
    const Bits magnitude = b & std::numeric_limits<Bits>::max();
    return b < 0 ? -std::int64_t(magnitude) : std::int64_t(magnitude);
}

// Length along the ray between two parameters.
quad along(quad t0, quad t1, quad nd) { return qabs(t0 - t1) * nd; }

// The root of `m` nearest to t (for a plane, its root).
quad nearest_root(const RootGeometry& m, quad t) { return qabs(t - m.lo) <= qabs(t - m.hi) ? m.lo : m.hi; }

// The kernel took the sphere's far root although the near one is valid and clear of the bands.
bool exit_root(const RootGeometry& m, quad t, quad eps) {
    return m.real && m.lo > eps && !m.near_eps && !m.tangent && qabs(t - m.hi) < qabs(t - m.lo);
}

// The kernel's t for its object is that object's root `root` within rounding, and rounding
// could have put that root on either side of epsilon (or the object is in its tangency band):
// accepting it where the reference did not is no misclassification.
bool kernel_excused(const RootGeometry& mk, quad t, quad eps, quad nd) {
    if (mk.tangent) return true;
    const quad root = nearest_root(mk, t);
    return along(root, eps, nd) <= mk.reach && along(t, root, nd) <= mk.reach;
}

// Rounding could have made the kernel reject the reference's accepted root a.t: tangency, a
// root within rounding of epsilon, or a root T cannot represent (|f|² or t* overflows T).
template <class T>
bool reference_excused(const RootGeometry& mr, const QuadAnswer& a, quad eps, quad nd) {
    return mr.tangent || along(a.t, eps, nd) <= mr.reach || mr.overflow || std::isinf(T(a.t));
}

// A disagreement about which object (or whether any) is hit that a band explains.
template <class T>
bool explained(int k, const RootGeometry& mk, quad t, const QuadAnswer& a, const RootGeometry& mr, quad eps, quad nd) {
    if (k >= 0 && kernel_excused(mk, t, eps, nd)) return true;
    if (a.id >= 0 && reference_excused<T>(mr, a, eps, nd)) return true;
    // Two objects at the same t within rounding: either may win.
    return k >= 0 && a.id >= 0 && along(nearest_root(mk, t), a.t, nd) <= mk.reach + mr.reach;
}

}  // namespace

template <class T>
Verdict judge(const QuadReference<T>& ref, std::size_t i, const lanecast::Hit<T>& got) {
    const QVec o = origin_of(ref.rays()[i]), d = direction_of(ref.rays()[i]);
    const QuadAnswer& a = ref.answers()[i];
    const int n = int(ref.objects().size());
    const quad eps = ref.epsilon();
    Verdict v;
    const bool valid = qfinite(o) && qfinite(d) && d * d > 0;
    const bool in_range = got.id >= 0 && got.id < n;
    if (got.id < -1 || got.id >= n || (got.id == -1 && !(got.t == std::numeric_limits<T>::infinity())))
        v.hard |= kMalformed;
    if (in_range) {
        if (!std::isfinite(got.t)) v.hard |= kNonFiniteHit;
        else if (!(quad(got.t) > eps)) v.hard |= kBehindEpsilon;
        if (!valid) v.hard |= kInvalidRayHit;
    }
    if (!valid || (v.hard & kMalformed) != 0) return v;

    const int k = in_range ? got.id : -1;
    const auto& objs = ref.objects();
    const RootGeometry& mr = ref.winners()[i];
    const RootGeometry mk = k == a.id ? mr : k >= 0 ? measure<T>(objs[std::size_t(k)], o, d, eps) : RootGeometry{};
    const quad t = quad(got.t), nd = qnorm(d);
    if (k >= 0 && objs[std::size_t(k)].is_sphere && std::isfinite(got.t) && exit_root(mk, t, eps)) v.hard |= kExitRoot;

    if (k != a.id) {
        v.ambiguous = explained<T>(k, mk, t, a, mr, eps, nd);
        v.misclassified = !v.ambiguous;
        return v;
    }
    if (k < 0 || !std::isfinite(got.t)) return v;
    if (objs[std::size_t(k)].is_sphere && mk.real) {
        // Same sphere; the same root? (Which of lo, hi each answer lies nearer.)
        const bool ref_lo = qabs(a.t - mk.lo) <= qabs(a.t - mk.hi), got_lo = qabs(t - mk.lo) <= qabs(t - mk.hi);
        if (ref_lo != got_lo) {
            // Whether the near root passes epsilon is the disagreement.
            v.ambiguous = got_lo ? kernel_excused(mk, t, eps, nd) : reference_excused<T>(mr, a, eps, nd);
            v.misclassified = !v.ambiguous;
            return v;
        }
    }
    if (mk.tangent) return v;  // t is ill-conditioned in the band: no error statistics
    const quad u = quad(std::numeric_limits<T>::epsilon()) / 2, diff = qabs(t - a.t);
    v.compared = true;
    v.error = double(diff * nd / (u * mr.metric_scale));
    v.conditioned = double(diff * nd / (u * mr.metric_scale * mr.kappa));
    v.kappa = double(mr.kappa);
    v.rel = double(diff / qabs(a.t));
    v.ulps = double(std::llabs(ordinal(got.t) - ordinal(T(a.t))));
    return v;
}

template <class T>
std::string describe(const QuadReference<T>& ref, std::size_t i, const lanecast::Hit<T>& got, const Verdict& v) {
    const lanecast::Ray<T>& r = ref.rays()[i];
    const QuadAnswer& a = ref.answers()[i];
    std::string what = v.misclassified ? " misclassified" : "";
    for (int k = 0; k < kHardKinds; ++k)
        if ((v.hard >> k) & 1u) what += std::string(" ") + hard_name(k);
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "case seed=%llu (%s) ray %zu (packet lane %zu): o=(%.17g, %.17g, %.17g) d=(%.17g, %.17g, %.17g) "
                  "kernel id=%d t=%.17g, quad id=%d t=%.17g:%s",
                  static_cast<unsigned long long>(ref.source().seed), ref.source().note.c_str(), i, i % 8,
                  double(r.ox), double(r.oy), double(r.oz), double(r.dx), double(r.dy), double(r.dz), got.id,
                  double(got.t), a.id, double(a.t), what.c_str());
    return buf;
}

template Verdict judge<float>(const QuadReference<float>&, std::size_t, const lanecast::Hit<float>&);
template Verdict judge<double>(const QuadReference<double>&, std::size_t, const lanecast::Hit<double>&);
template std::string describe<float>(const QuadReference<float>&, std::size_t, const lanecast::Hit<float>&, const Verdict&);
template std::string describe<double>(const QuadReference<double>&, std::size_t, const lanecast::Hit<double>&, const Verdict&);

}  // namespace numerics
