#pragma once
// The orthographic special case d = (0, 0, −1), stable formulation. With a = 1 the stable
// solve's Δ = r² − |f + (b′/a)d|² reduces exactly to r² − (fx² + fy²) and b′ = fz, so the
// roots are fz ∓ √Δ: no divide at all, and fx, fy, fz are shared by whole rows of a render.
// Δ equals the general solve's bit for bit; the near root fz − √Δ replaces c/q (a few ulp
// apart, both accurate away from the sphere's surface).
#include "common/batch3.hpp"

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Roots fz ∓ √Δ of one sphere for W orthographic rays with offsets f (= o − c).
template <class T, class Arch>
inline Batch<T, Arch> ortho_sphere(const Batch3<T, Arch>& f, Batch<T, Arch> r2, Batch<T, Arch> eps,
                                   Mask<T, Arch>& ok) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    const B delta = r2 - (f.x * f.x + f.y * f.y);
    ok = ok & (delta >= B(T(0)));
    if (xsimd::none(ok)) return B(T(0));
    const B sq = xsimd::sqrt(delta);
    return S::choose_root(f.z - sq, f.z + sq, eps, ok);
}

}  // namespace
}  // namespace lanecast::detail
