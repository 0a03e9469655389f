#include <numerics/root_geometry.hpp>

#include "quad_math.hpp"

#include <limits>

namespace numerics {

template <class T>
RootGeometry measure(const QuadObject& obj, const QVec& o, const QVec& d, quad eps) noexcept {
    const quad u = quad(std::numeric_limits<T>::epsilon()) / 2, k8u = 8 * u;
    const quad dd = d * d, nd = sqrtq(dd);
    RootGeometry m;
    if (obj.is_sphere) {
        const QVec f = o - obj.c;
        const quad tc = -(f * d) / dd, l = qnorm(f + tc * d), flen = qnorm(f);
        m.metric_scale = qnorm(o) + qnorm(obj.c) + obj.r;
        m.tangent = qabs(l - obj.r) <= k8u * (flen + obj.r);
        m.overflow = f * f > quad(std::numeric_limits<T>::max());
        m.real = l <= obj.r;
        m.cancels = dd * (obj.r - l) * (obj.r + l) <= 16 * u * (f * d) * (f * d);
        if (m.real) {
            const quad half_chord = sqrtq((obj.r - l) * (obj.r + l));
            m.lo = tc - half_chord / nd, m.hi = tc + half_chord / nd;
            m.kappa = half_chord > 0 ? 1 + l / half_chord : qinf();
        }
        m.reach = k8u * (flen + obj.r) * m.kappa;
    } else {
        const quad den = d * obj.n, num = (obj.a - o) * obj.n, ao = qnorm(obj.a - o), sine = qabs(den) / nd;
        m.real = den != 0;
        m.lo = m.hi = num / den;
        // S = |o| + |a| + |t d|: without the last term a correctly rounded t of a far, grazing
        // hit (|t d| ≫ |o| + |a|) would score |t d| / (|o| + |a|) ulps.
        m.metric_scale = qnorm(o) + qnorm(obj.a) + (m.real ? qabs(m.lo) * nd : 0);
        m.kappa = sine > 0 ? 1 / sine : qinf();
        m.reach = m.real ? k8u * (ao + qabs(m.lo) * nd) * m.kappa : qinf();
        m.tangent = qabs(den) <= k8u * nd;
    }
    if (m.real) m.near_eps = qabs(m.lo - eps) * nd <= m.reach || qabs(m.hi - eps) * nd <= m.reach;
    m.accepted = !m.real ? qinf() : m.lo > eps ? m.lo : m.hi > eps ? m.hi : qinf();
    return m;
}

template RootGeometry measure<float>(const QuadObject&, const QVec&, const QVec&, quad) noexcept;
template RootGeometry measure<double>(const QuadObject&, const QVec&, const QVec&, quad) noexcept;

}  // namespace numerics
