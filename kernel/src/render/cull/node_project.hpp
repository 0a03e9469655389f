#pragma once
// Where the 8 children of a BVH node can appear on screen, and how near (docs/design.md §10,
// §13): per child the pixel rectangle its padded box can cover and a lower bound of every root
// inside it, in float, rounded outward. The loops run over the 8 children with the float boxes'
// SoA layout, so the compiler turns each into one 8-lane vector operation.
//
// Why nothing is lost. A sphere's computed root places the hit point within K·u·(|f| + r) of
// the sphere (docs/design.md §12), so inside the box widened by `pad` = (16 u_float +
// 64 u_T)(S + M), S = the view's origins' reach and M = the tree's extent; 8 u_float of it also
// covers rounding the box offsets to float. Every root is then at least the distance from the
// origin to the padded box, less 2^-20 of it for the unit directions (|D| ≤ 1 + 2u) and the
// float sum. Pinhole: a corner's camera coordinates (u, v, depth) are sums of three float
// products, each off by at most err = 4 u_float · L (L = the corner offsets' L1 reach), so a
// corner's slope u/depth is off by at most 1.25·err/depth·(1 + |slope|) where depth ≥ 16·err;
// the rays' own slopes (directions rounded in T from a basis rounded to float) by ray_slack·
// (1 + max|slope|)². A box nearer the eye's plane than 16·err is bounded per axis by the side
// of the eye its corners lie on: with every corner's u ≥ q > err, each of its points in front of
// the eye has slope ≥ (q − err)/(top depth + err); with corners on both sides, by nothing.
#include "bvh/bvh.hpp"
#include "render/cull/cull_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Per child: the pixels [c0, c1] × [r0, r1] (within the frame) its box can cover, and `near`
/// ≤ every root inside it. `valid` bit c: child c exists and may be seen; the others have an
/// empty rectangle (c0 > c1, r0 > r1) and near = +inf.
struct ChildRects {
    float near[kBvhWidth];
    int c0[kBvhWidth], c1[kBvhWidth], r0[kBvhWidth], r1[kBvhWidth];
    unsigned valid;
};

/// floor and ceil of x clamped to [−1, n] (NaN: −1 and n, the conservative ends).
inline int floor_pixel(float x, int n) noexcept { return x >= float(n) ? n : x > -1.0f ? int(std::floor(x)) : -1; }
inline int ceil_pixel(float x, int n) noexcept { return x > -1.0f ? (x < float(n) ? int(std::ceil(x)) : n) : -1; }

inline void clear(ChildRects& out) noexcept {
    out.valid = 0;
    for (int c = 0; c < kBvhWidth; ++c)
        out.c0[c] = out.r0[c] = 1, out.c1[c] = out.r1[c] = 0, out.near[c] = std::numeric_limits<float>::infinity();
}

inline void clip_to_frame(ChildRects& out, int c, int hres, int vres) noexcept {
    out.c0[c] = std::max(out.c0[c], 0), out.c1[c] = std::min(out.c1[c], hres - 1);
    out.r0[c] = std::max(out.r0[c], 0), out.r1[c] = std::min(out.r1[c], vres - 1);
    if (out.c0[c] <= out.c1[c] && out.r0[c] <= out.r1[c]) {
        out.valid |= 1u << c;
    } else {
        out.c0[c] = out.r0[c] = 1, out.c1[c] = out.r1[c] = 0, out.near[c] = std::numeric_limits<float>::infinity();
    }
}

/// Orthographic rays o = (x, y, zw), d = (0, 0, −1): a 2D box overlap, and near = zw − top.
inline void project_ortho(const BvhNode& n, const BoxProjection& p, int hres, int vres, ChildRects& out) noexcept {
    clear(out);
    for (int c = 0; c < kBvhWidth; ++c) {
        if (!(n.box[0][c] <= n.box[3][c])) continue;  // an empty slot
        const float hc = p.hc, vc = p.vc;
        out.c0[c] = floor_pixel((n.box[0][c] - p.pad) * p.inv_s + hc, hres);
        out.c1[c] = ceil_pixel((n.box[3][c] + p.pad) * p.inv_s + hc, hres);
        out.r0[c] = floor_pixel((n.box[1][c] - p.pad) * p.inv_s + vc, vres);
        out.r1[c] = ceil_pixel((n.box[4][c] + p.pad) * p.inv_s + vc, vres);
        out.near[c] = p.zw - (n.box[5][c] + p.pad);
        clip_to_frame(out, c, hres, vres);
    }
}

/// The gap between the eye (the origin of lo, hi) and child c's box along axis a.
inline float gaps(const float (&lo)[3][kBvhWidth], const float (&hi)[3][kBvhWidth], int a, int c) noexcept {
    return std::max(std::max(lo[a][c], -hi[a][c]), 0.0f);
}

/// Pinhole rays from the eye: each child's 8 corners projected to slopes u/depth, v/depth.
inline void project_pinhole(const BvhNode& n, const BoxProjection& p, int hres, int vres, ChildRects& out) noexcept {
    constexpr float inf = std::numeric_limits<float>::infinity(), uf = 0x1p-24f;
    float lo[3][kBvhWidth], hi[3][kBvhWidth], reach[kBvhWidth], dist2[kBvhWidth];
    for (int c = 0; c < kBvhWidth; ++c) reach[c] = 0, dist2[c] = 0;
    for (int a = 0; a < 3; ++a)
        for (int c = 0; c < kBvhWidth; ++c) {
            lo[a][c] = (n.box[a][c] - p.pad) - p.e[a], hi[a][c] = (n.box[a + 3][c] + p.pad) - p.e[a];
            reach[c] += std::max(std::fabs(lo[a][c]), std::fabs(hi[a][c]));
            const float gap = gaps(lo, hi, a, c);
            dist2[c] += gap * gap;
        }
    float su0[kBvhWidth], su1[kBvhWidth], sv0[kBvhWidth], sv1[kBvhWidth], z0[kBvhWidth], z1[kBvhWidth];
    float pu0[kBvhWidth], pu1[kBvhWidth], pv0[kBvhWidth], pv1[kBvhWidth];
    for (int c = 0; c < kBvhWidth; ++c) su0[c] = sv0[c] = z0[c] = pu0[c] = pv0[c] = inf, su1[c] = sv1[c] = z1[c] = pu1[c] = pv1[c] = -inf;
    for (int k = 0; k < 8; ++k)
        for (int c = 0; c < kBvhWidth; ++c) {
            const float x = k & 1 ? hi[0][c] : lo[0][c], y = k & 2 ? hi[1][c] : lo[1][c], z = k & 4 ? hi[2][c] : lo[2][c];
            const float pu = (p.u[0] * x + p.u[1] * y) + p.u[2] * z, pv = (p.v[0] * x + p.v[1] * y) + p.v[2] * z;
            const float depth = -((p.w[0] * x + p.w[1] * y) + p.w[2] * z);
            const float inv = 1 / depth, su = pu * inv, sv = pv * inv;  // one divide: ray_slack covers its rounding
            z0[c] = std::min(z0[c], depth), z1[c] = std::max(z1[c], depth);
            pu0[c] = std::min(pu0[c], pu), pu1[c] = std::max(pu1[c], pu), pv0[c] = std::min(pv0[c], pv), pv1[c] = std::max(pv1[c], pv);
            su0[c] = std::min(su0[c], su), su1[c] = std::max(su1[c], su);
            sv0[c] = std::min(sv0[c], sv), sv1[c] = std::max(sv1[c], sv);
        }
    clear(out);
    for (int c = 0; c < kBvhWidth; ++c) {
        if (!(n.box[0][c] <= n.box[3][c])) continue;  // an empty slot
        const float err = 4 * uf * reach[c];
        if (z1[c] < -err) continue;  // wholly behind the eye: every ray moves forward
        // Beyond ~1.8e19 (double scenes) the squares overflow: the largest gap still bounds it.
        const float dist = std::isinf(dist2[c]) ? std::max(std::max(gaps(lo, hi, 0, c), gaps(lo, hi, 1, c)), gaps(lo, hi, 2, c))
                                                : std::sqrt(dist2[c]);
        out.near[c] = dist * (1 - 0x1p-20f);
        float ulo = su0[c], uhi = su1[c], vlo = sv0[c], vhi = sv1[c], slack;
        if (z0[c] > 16 * err) {
            const float most = std::max(std::max(std::fabs(ulo), std::fabs(uhi)), std::max(std::fabs(vlo), std::fabs(vhi)));
            slack = (1.25f * err / z0[c] + p.ray_slack) * ((1 + most) * (1 + most));
        } else {
            // The box reaches the eye's plane: its points in front of the eye (0 < depth ≤ z1 +
            // err) lie on one side of a slope, or anywhere, per axis.
            const float top = z1[c] + err;
            float most = 0;
            auto side = [&](float q0, float q1, float& s0, float& s1) {
                constexpr float shrink = 1 - 0x1p-20f;  // the divide's rounding, towards the other side
                s0 = -inf, s1 = inf;
                if (q0 - err > 0) s0 = (q0 - err) / top * shrink, most = std::max(most, s0);
                else if (q1 + err < 0) s1 = (q1 + err) / top * shrink, most = std::max(most, -s1);
            };
            side(pu0[c], pu1[c], ulo, uhi);
            side(pv0[c], pv1[c], vlo, vhi);
            slack = p.ray_slack * ((1 + most) * (1 + most));
        }
        out.c0[c] = floor_pixel((ulo - slack) * p.per_slope + p.hc, hres);
        out.c1[c] = ceil_pixel((uhi + slack) * p.per_slope + p.hc, hres);
        out.r0[c] = floor_pixel((vlo - slack) * p.per_slope + p.vc, vres);
        out.r1[c] = ceil_pixel((vhi + slack) * p.per_slope + p.vc, vres);
        clip_to_frame(out, c, hres, vres);
    }
}

}  // namespace
}  // namespace lanecast::detail
