#pragma once
// The pinhole renderer's inner loop: one 8-column tile of rays from the eye, a vector of pixels
// at a time (tile_vectors.hpp). Each vector's directions are formed in T exactly as pinhole_ray
// forms them, and each sphere is solved with the stable formulation of intersect_sphere.hpp —
// the same operations in the same order — with f = e − c and c = |f|² − r² read from the
// per-view arrays instead of recomputed: the answers are the packet path's bit for bit. Binned
// tiles are front to back: the loop stops once every lane's hit is nearer than the next
// sphere's lower bound. Planes are tested after the spheres.
#include "render/pinhole/pinhole_tile.hpp"
#include "render/tile_vectors.hpp"

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// sphere_stable (intersect_sphere.hpp) with the eye-only terms hoisted: f = e − centre and
/// c = |f|² − r² are the values that function computes from r.o = e, given here per view.
template <class T, class Arch>
inline Batch<T, Arch> pinhole_sphere(const RayLanes<T, Arch>& r, const Batch3<T, Arch>& f, Batch<T, Arch> c,
                                     Batch<T, Arch> r2, Mask<T, Arch>& ok) noexcept {
    return stable_roots(r, f, r2, r.eps, ok, [c] { return c; });
}

template <class T, class Arch, bool Planes, bool Binned>
void pinhole_tile_kernel(const PinholeTile<T>& tl) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    using V = TileVectors<T, Arch>;
    const Batch3<T, Arch> eye{B(tl.ex), B(tl.ey), B(tl.ez)};
    using C = PinholeColumns;
    const T* const* const s = tl.spheres.value;
    const TileFrame out = frame_of(tl);
    const V tv(tl.xs, tl.c0, tl.w);
    for (int r = 0; r < tl.h; r += V::BH) {
        const B yv = tv.y(tl.ys, tl.r0, r);
        const int row_lo = tl.r0 + r, row_hi = row_lo + V::BH - 1;
        for (int k = 0; k < V::NSUB; ++k) {
            const unsigned bits = tv.bits(k, r, tl.h);
            const typename S::M active = tv.active(bits);
            // D = (x u + y v) − d w, normalized by 1/√(D·D): pinhole_ray's operations.
            const B dx = (tv.x[k] * B(tl.ux) + yv * B(tl.vx)) - B(tl.dwx);
            const B dy = (tv.x[k] * B(tl.uy) + yv * B(tl.vy)) - B(tl.dwy);
            const B dz = (tv.x[k] * B(tl.uz) + yv * B(tl.vz)) - B(tl.dwz);
            const B inv = B(T(1)) / xsimd::sqrt((dx * dx + dy * dy) + dz * dz);
            const RayLanes<T, Arch> ray = make_lanes(eye, {dx * inv, dy * inv, dz * inv}, active, B(tl.epsilon), S::inf());
            B best_t = V::first_t(bits, active), best_id = S::no_id();
            for (std::size_t i = 0; i < tl.spheres.n; ++i) {
                if constexpr (Binned) {
                    if (xsimd::all(best_t < B(s[C::lower][i]))) break;
                    if (row_hi < tl.spheres.row0[i] || row_lo > tl.spheres.row1[i]) continue;
                }
                typename S::M ok;
                const Batch3<T, Arch> f{B(s[C::fx][i]), B(s[C::fy][i]), B(s[C::fz][i])};
                const B t = pinhole_sphere(ray, f, B(s[C::c][i]), B(s[C::r2][i]), ok);
                if (xsimd::none(ok)) continue;
                S::template commit<true>(ok, t, B(s[C::id][i]), best_t, best_id);
            }
            if constexpr (Planes) {
                Gather<T, Arch, false> g{best_t, best_id, active};
                planes_nearest(tl.planes, ray, g);
                best_t = g.t, best_id = g.id;
            }
            store_block(out, r, k * V::BW, bits, unscaled(ray, best_t), best_id);
        }
    }
}

template <class T, class Arch>
void fill_pinhole(PinholeTileFn<T> (&k)[2][2]) noexcept {
    k[0][0] = &pinhole_tile_kernel<T, Arch, false, false>;
    k[0][1] = &pinhole_tile_kernel<T, Arch, false, true>;
    k[1][0] = &pinhole_tile_kernel<T, Arch, true, false>;
    k[1][1] = &pinhole_tile_kernel<T, Arch, true, true>;
}

template <class Arch>
PinholeKernels make_pinhole_kernels() noexcept {
    PinholeKernels k{};
    fill_pinhole<float, Arch>(k.f32);
    fill_pinhole<double, Arch>(k.f64);
    return k;
}

}  // namespace
}  // namespace lanecast::detail
