#pragma once
// The pinhole renderer's inner loop: one 8-column tile of rays from the eye. A vector covers W
// pixels (2 rows × 8 columns for 16-lane float on AVX-512). Each vector's directions are formed
// in T exactly as pinhole_ray forms them, and each sphere is solved with the stable formulation
// of intersect_sphere.hpp — the same operations in the same order — with f = e − c and
// c = |f|² − r² read from the per-view arrays instead of recomputed: the answers are the packet
// path's bit for bit. Binned tiles are front to back: the loop stops once every lane's hit is
// nearer than the next sphere's lower bound. Planes are tested after the spheres.
#include "render/pinhole/pinhole_tile.hpp"
#include "render/tile_kernel.hpp"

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
    using M = typename S::M;
    // Lanes per vector; columns and rows per vector; vectors per tile row; all lanes.
    constexpr int W = S::W, BW = VectorShape<W>::cols, BH = VectorShape<W>::rows, NSUB = VectorShape<W>::per_tile_row;
    constexpr unsigned kFull = (1u << W) - 1u;
    const Batch3<T, Arch> eye{B(tl.ex), B(tl.ey), B(tl.ez)};
    OrthoTile<T> out{};
    out.hres = tl.hres, out.vres = tl.vres, out.c0 = tl.c0, out.r0 = tl.r0;
    out.t_out = tl.t_out, out.id_out = tl.id_out, out.palette8 = tl.palette8, out.rgb8_out = tl.rgb8_out;

    B xv[NSUB];
    unsigned colbits[NSUB];
    tile_columns(tl.xs, tl.c0, tl.w, xv, colbits);
    const M upper = S::lanes(BH > 1 ? ~0u << BW : 0u, 0);
    const M all = S::lanes(~0u, 0);
    for (int r = 0; r < tl.h; r += BH) {
        const bool second_row = BH > 1 && r + 1 < tl.h;
        const B yv = BH > 1 ? xsimd::select(upper, B(tl.ys[tl.r0 + r + 1]), B(tl.ys[tl.r0 + r])) : B(tl.ys[tl.r0 + r]);
        const unsigned rowbits = BH == 1 || second_row ? ~0u : (1u << BW) - 1u;
        const int row_lo = tl.r0 + r, row_hi = row_lo + BH - 1;
        for (int k = 0; k < NSUB; ++k) {
            const unsigned bits = colbits[k] & rowbits & kFull;
            const bool full = bits == kFull;
            const M active = full ? all : S::lanes(bits, 0);
            // D = (x u + y v) − d w, normalized by 1/√(D·D): pinhole_ray's operations.
            const B dx = (xv[k] * B(tl.ux) + yv * B(tl.vx)) - B(tl.dwx);
            const B dy = (xv[k] * B(tl.uy) + yv * B(tl.vy)) - B(tl.dwy);
            const B dz = (xv[k] * B(tl.uz) + yv * B(tl.vz)) - B(tl.dwz);
            const B inv = B(T(1)) / xsimd::sqrt((dx * dx + dy * dy) + dz * dz);
            const RayLanes<T, Arch> ray =
                make_lanes(eye, {dx * inv, dy * inv, dz * inv}, active, B(tl.epsilon), S::inf());
            // Inactive lanes start at −inf: they never commit and never hold up the early exit.
            B best_t = full ? S::inf() : xsimd::select(active, S::inf(), -S::inf()), best_id = S::no_id();
            for (std::size_t i = 0; i < tl.ns; ++i) {
                if constexpr (Binned) {
                    if (xsimd::all(best_t < B(tl.lower[i]))) break;
                    if (row_hi < tl.row0[i] || row_lo > tl.row1[i]) continue;
                }
                M ok;
                const Batch3<T, Arch> f{B(tl.fx[i]), B(tl.fy[i]), B(tl.fz[i])};
                const B t = pinhole_sphere(ray, f, B(tl.c[i]), B(tl.r2[i]), ok);
                if (xsimd::none(ok)) continue;
                S::template commit<true>(ok, t, B(tl.id[i]), best_t, best_id);
            }
            if constexpr (Planes) {
                Gather<T, Arch, false> g{best_t, best_id, active};
                planes_nearest(tl.planes, ray, g);
                best_t = g.t, best_id = g.id;
            }
            store_block(out, r, k * BW, bits, unscaled(ray, best_t), best_id);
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
