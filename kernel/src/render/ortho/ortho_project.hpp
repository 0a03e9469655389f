#pragma once
// Where a sphere can appear in an orthographic view (docs/design.md §10): the pixel rectangle of
// its projected disk, widened for rounding, for the per-view binning (ortho_bins.cpp, and the
// pinhole binning's tile rectangles). The culled render tests the same reach (render/cull/).
#include "render/ortho/ortho_bins.hpp"

#include <algorithm>
#include <cmath>

namespace lanecast::detail {
// Internal linkage: included by ISA files too, each of which gets its own copy.
namespace {

/// Pixels [c0, c1] × [r0, r1], inclusive; empty when c0 > c1.
struct PixelRect {
    int c0, c1, r0, r1;
    [[nodiscard]] bool empty() const noexcept { return c0 > c1 || r0 > r1; }
};

// floor and ceil of x clamped to [−1, n]: plain integer conversions and min/max, no branches
// (the baseline x86-64 build has no roundsd, and libm calls per sphere cost more than the rest
// of the binning).
inline int floor_in(double x, int n) noexcept {
    x = std::min(std::max(x, -1.0), double(n));
    const int i = int(x);
    return i - int(double(i) > x);
}
inline int ceil_in(double x, int n) noexcept {
    x = std::min(std::max(x, -1.0), double(n));
    const int i = int(x);
    return i + int(double(i) < x);
}

/// The view's terms of the pixel-rectangle solve: 1/s, the unit roundoff of the render's
/// precision, the frame's extent s(hres + vres), the pixel-centre offsets and the frame size.
struct DiskView {
    double inv_s, u, window, hc, vc;
    int hres, vres;
};

/// The pixel centres that can hit a sphere: |x − cx| and |y − cy| within r plus a slack that
/// covers the rounding, in T, of the origins (2u|x|), of the centre and of the offsets
/// (2u(|x| + |c|)) and of Δ (a few u·r²) — 32u of the extent is generous. Outside it
/// fx² + fy² > r² in rounded arithmetic too, so Δ < 0 and the unbinned kernel misses. Spheres
/// entirely behind the view plane (`visible` false: fz + r <= epsilon) get no pixels.
inline PixelRect disk_pixels(const DiskView& w, double cx, double cy, double r, bool visible) noexcept {
    const double reach = r + 32 * w.u * (std::fabs(cx) + std::fabs(cy) + r + w.window);
    // Pixel c's centre is at s(c − n/2 + 0.5): solve for c, clamp to the image.
    const PixelRect p{std::max(ceil_in((cx - reach) * w.inv_s + w.hc, w.hres), 0),
                      std::min(floor_in((cx + reach) * w.inv_s + w.hc, w.hres), w.hres - 1),
                      std::max(ceil_in((cy - reach) * w.inv_s + w.vc, w.vres), 0),
                      std::min(floor_in((cy + reach) * w.inv_s + w.vc, w.vres), w.vres - 1)};
    return visible ? p : PixelRect{0, -1, 0, -1};
}

/// The binning's tiles (kTileCols × kTileRows) of disk_pixels.
inline TileRect disk_rect(const DiskView& w, double cx, double cy, double r, bool visible) noexcept {
    const PixelRect p = disk_pixels(w, cx, cy, r, visible);
    if (p.empty()) return TileRect{0, -1, 0, -1, 0, -1};
    // c0, c1, r0, r1 >= 0 here: unsigned division is a shift.
    return TileRect{int(unsigned(p.c0) / kTileCols), int(unsigned(p.c1) / kTileCols), int(unsigned(p.r0) / kTileRows),
                    int(unsigned(p.r1) / kTileRows), p.r0, p.r1};
}

}  // namespace
}  // namespace lanecast::detail
