#pragma once
// The pixels each sphere of a culled leaf can reach (docs/design.md §10 "Views at scale"): the
// binning's projections (pinhole_project.hpp's sphere_pixels, ortho_project.hpp's disk_pixels)
// evaluated in T, a vector of spheres at a time, with a quarter-pixel margin where the binning
// keeps one or two pixels (the culled tiles test each sphere against single pixels, so a loose
// rectangle costs solves), plus a margin for evaluating them in T.
#include "common/simd_common.hpp"
#include "render/cull/cull_view.hpp"

#include <limits>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Pixels [c0, c1] × [r0, r1] of the image, inclusive (c0 > c1: none), per sphere of a leaf,
/// as whole numbers in T (exact: an image is at most 10^6 pixels across).
template <class T>
struct LeafRects {
    alignas(64) T c0[32], c1[32], r0[32], r1[32];
};

/// Pixels [lo − margin, hi + margin] (pixel units) of n, clamped to the image: the ceil and
/// floor of ortho_project.hpp's ceil_in / floor_in, W at a time. NaN bounds give the image.
template <class B>
void pixel_span(B lo, B hi, B margin, int n, B& first, B& last) noexcept {
    using T = typename B::value_type;
    const B low(T(-1)), high = B(T(n));
    lo = lo - margin, hi = hi + margin;
    first = xsimd::ceil(xsimd::select(lo > low, xsimd::min(lo, high), low));
    last = xsimd::floor(xsimd::select(hi < high, xsimd::max(hi, low), high));
    first = xsimd::max(first, B(T(0))), last = xsimd::min(last, B(T(n - 1)));
}

/// The rectangles of leaf spheres [s0, s0 + W) from their view terms f0, f1, f2 (LeafSpheres:
/// pinhole f = e − c, orthographic cx, cy and zw − cz), radius r and, pinhole, len = |f|.
/// Pinhole: R = r + 32u(|f| + r) covers the rays' and f's rounding, as in sphere_pixels; each
/// axis's interval is that of the lines from the eye tangent to the sphere of radius R. A
/// sphere not clearly in front of the eye's plane (depth ≤ 2R, where z² − R² would lose digits;
/// or a term that overflowed) may reach every pixel; one entirely behind it (depth < −R) none.
/// With depth > 2R each term carries at most ~16u of relative error, so 64u of the magnitudes
/// (in pixels) covers their rounding. Orthographic: disk_pixels' reach r + 32u(|cx| + |cy| + r
/// + window) around the centre; none when the sphere lies behind the view plane (fz + r <= ε).
template <class T, class Arch, bool Pinhole>
void leaf_rects(const CullView<T>& v, Batch<T, Arch> f0, Batch<T, Arch> f1, Batch<T, Arch> f2, Batch<T, Arch> r,
                Batch<T, Arch> len, int s0, LeafRects<T>& out) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    const B u(std::numeric_limits<T>::epsilon()), slack = B(T(64)) * u;
    const B per = B(T(v.per)), hc = B(T(v.hc)), vc = B(T(v.vc));
    B c0, c1, r0, r1;
    if constexpr (Pinhole) {
        const Frame3& fr = v.frame;
        const B R = r + B(T(32)) * u * (len + r);
        // The centre relative to the eye is −f: camera coordinates u, v and depth along −w.
        const B pu = -((f0 * B(T(fr.u.x)) + f1 * B(T(fr.u.y))) + f2 * B(T(fr.u.z)));
        const B pv = -((f0 * B(T(fr.v.x)) + f1 * B(T(fr.v.y))) + f2 * B(T(fr.v.z)));
        const B z = (f0 * B(T(fr.w.x)) + f1 * B(T(fr.w.y))) + f2 * B(T(fr.w.z));
        const B den = z * z - R * R, k = B(T(v.distance)) / den;
        // Tangent lines X/d through the eye: |d·p − X·z| = R·√(d² + X²), solved for X, in pixels.
        const B mu = k * pu * z * per, hu = k * R * xsimd::sqrt(pu * pu + den) * per;
        const B mv = k * pv * z * per, hv = k * R * xsimd::sqrt(pv * pv + den) * per;
        const B quarter(T(0.25));
        pixel_span(mu - hu + hc, mu + hu + hc, quarter + slack * ((xsimd::abs(mu) + hu) + hc), v.hres, c0, c1);
        pixel_span(mv - hv + vc, mv + hv + vc, quarter + slack * ((xsimd::abs(mv) + hv) + vc), v.vres, r0, r1);
        const B sum = ((mu + hu) + (mv + hv)) * B(T(0));  // 0, or NaN where a term is not finite
        const auto projected = (z > B(T(2)) * R) & (sum == B(T(0)));
        c0 = xsimd::select(projected, c0, B(T(0))), c1 = xsimd::select(projected, c1, B(T(v.hres - 1)));
        r0 = xsimd::select(projected, r0, B(T(0))), r1 = xsimd::select(projected, r1, B(T(v.vres - 1)));
        c1 = xsimd::select(z < -R, B(T(-1)), c1);
    } else {
        const B reach = r + B(T(32)) * u * (((xsimd::abs(f0) + xsimd::abs(f1)) + r) + B(T(v.window)));
        const B x0 = (f0 - reach) * per + hc, x1 = (f0 + reach) * per + hc;
        const B y0 = (f1 - reach) * per + vc, y1 = (f1 + reach) * per + vc;
        pixel_span(x0, x1, slack * (xsimd::abs(x0) + xsimd::abs(x1)), v.hres, c0, c1);
        pixel_span(y0, y1, slack * (xsimd::abs(y0) + xsimd::abs(y1)), v.vres, r0, r1);
        c1 = xsimd::select(f2 + r > B(v.epsilon), c1, B(T(-1)));  // fz + r > ε, as the binning tests it
    }
    c0.store_aligned(out.c0 + s0), c1.store_aligned(out.c1 + s0);
    r0.store_aligned(out.r0 + s0), r1.store_aligned(out.r1 + s0);
}

}  // namespace
}  // namespace lanecast::detail
