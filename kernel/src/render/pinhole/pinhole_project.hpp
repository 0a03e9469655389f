#pragma once
// Where a sphere can appear in a pinhole view, and how near (docs/design.md §13): the pixel
// rectangle of its projection, widened for rounding, and a lower bound of its roots, for the
// per-view binning (pinhole_bins.cpp). The culled render uses the same reach and bound, W
// spheres at a time (render/cull/cull_leaf.hpp).
#include "common/rounding.hpp"
#include "render/ortho/ortho_project.hpp"
#include "render/pinhole/pinhole_basis.hpp"
#include "render/pinhole/pinhole_tile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lanecast::detail {
// Internal linkage: included by ISA files too, each of which gets its own copy.
namespace {

inline int floor_clamped(double x, int lo, int hi) noexcept {
    if (!(x > lo)) return lo;
    if (!(x < hi)) return hi;
    const int i = int(x);
    return double(i) > x ? i - 1 : i;
}

// The view-plane interval [lo, hi] of lines from the eye through a circle of radius R at
// lateral offset p and depth z > R (camera coordinates, view plane at distance d): the lines
// X/d = slope with |d·p − X·z| ≤ R·√(d² + X²), i.e. the roots of X²(z² − R²) − 2dpzX + d²(p² − R²).
// `den` = z² − R² and `k` = d / den are shared by the u and v intervals.
inline void projected_interval(double p, double z, double R, double den, double k, double& lo, double& hi) noexcept {
    const double mid = k * p * z;
    const double half = k * R * std::sqrt(p * p + den);
    lo = mid - half, hi = mid + half;
}

// Which pixels sphere (f, r) can reach. A sphere crossing the eye's plane (|z| ≤ R) may project
// anywhere: every pixel. One entirely behind it (z < −R) cannot be hit (t > epsilon ≥ 0 and
// every ray moves forward, D·(−w) = d > 0). R widens r by 32u(|f| + r), which covers the
// rounding of the rays (directions within a few u), of f, and of Δ = r² − |g|² (the packet
// solve's Δ ≥ 0 implies the exact miss distance is below r + ~6u|f|); the columns and rows are
// widened by a further pixel. Rows are kept as pixel rows for the kernel's per-vector test.
inline PixelRect sphere_pixels(double fx, double fy, double fz, double len, double r, double u, const Frame3& fr,
                               const PinholeCamera& cam, const ViewPlane& vp) noexcept {
    const double R = r + 32 * u * (len + r);
    // Centre relative to the eye: −f; camera coordinates (u, v, depth along −w).
    const double pu = -(fx * fr.u.x + fy * fr.u.y + fz * fr.u.z);
    const double pv = -(fx * fr.v.x + fy * fr.v.y + fz * fr.v.z);
    const double z = fx * fr.w.x + fy * fr.w.y + fz * fr.w.z;
    const PixelRect none{0, -1, 0, -1};
    if (z < -R) return none;
    int c0 = 0, c1 = vp.hres - 1, r0 = 0, r1 = vp.vres - 1;
    if (z > R) {
        // Pixels per view-plane unit (z / s); its rounding is far inside the pixel of margin.
        const double per = cam.zoom / vp.pixel_size, hc = 0.5 * vp.hres - 0.5, vc = 0.5 * vp.vres - 0.5;
        const double den = z * z - R * R, k = cam.distance / den;
        double xlo, xhi, ylo, yhi;
        projected_interval(pu, z, R, den, k, xlo, xhi);
        projected_interval(pv, z, R, den, k, ylo, yhi);
        c0 = floor_clamped(xlo * per + hc, -1, vp.hres) - 1, c1 = floor_clamped(xhi * per + hc, -1, vp.hres) + 2;
        r0 = floor_clamped(ylo * per + vc, -1, vp.vres) - 1, r1 = floor_clamped(yhi * per + vc, -1, vp.vres) + 2;
        c0 = std::max(c0, 0), r0 = std::max(r0, 0), c1 = std::min(c1, vp.hres - 1), r1 = std::min(r1, vp.vres - 1);
    }
    return {c0, c1, r0, r1};
}

/// The binning's tiles (kPinTileCols × kPinTileRows) of sphere_pixels.
inline TileRect sphere_rect(double fx, double fy, double fz, double len, double r, double u, const Frame3& fr,
                            const PinholeCamera& cam, const ViewPlane& vp) noexcept {
    const PixelRect p = sphere_pixels(fx, fy, fz, len, r, u, fr, cam, vp);
    if (p.empty()) return TileRect{0, -1, 0, -1, 0, -1};
    return {p.c0 / kPinTileCols, p.c1 / kPinTileCols, p.r0 / kPinTileRows, p.r1 / kPinTileRows, p.r0, p.r1};
}

// No computed root of the sphere lies below this (docs/design.md §6's stable solve on unit-length
// directions, |D| ≤ 1 + 2u): the near root is c/q ≥ (|f|² − r² − 4u(|f|² + r²)) / (|d|(|f| + r)(1 + ku))
// ≥ ((|f| − r) − 4u(|f| + r)) / (1 + ku), and a far root is never below the near one. The
// margins 16u below are four times those terms. Rounded down to float for the sort.
inline float root_floor(double len, double r, double u) noexcept {
    const double low = ((len - r) - 16 * u * (len + r)) * (1 - 16 * u);
    return low < 0 ? -std::numeric_limits<float>::infinity() : float_below(low);
}

}  // namespace
}  // namespace lanecast::detail
