#include "pinhole_bins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lanecast::detail {

namespace {

int floor_clamped(double x, int lo, int hi) noexcept {
    if (!(x > lo)) return lo;
    if (!(x < hi)) return hi;
    const int i = int(x);
    return double(i) > x ? i - 1 : i;
}

// The view-plane interval [lo, hi] of lines from the eye through a circle of radius R at
// lateral offset p and depth z > R (camera coordinates, view plane at distance d): the lines
// X/d = slope with |d·p − X·z| ≤ R·√(d² + X²), i.e. the roots of X²(z² − R²) − 2dpzX + d²(p² − R²).
// `den` = z² − R² and `k` = d / den are shared by the u and v intervals.
void projected_interval(double p, double z, double R, double den, double k, double& lo, double& hi) noexcept {
    const double mid = k * p * z;
    const double half = k * R * std::sqrt(p * p + den);
    lo = mid - half, hi = mid + half;
}

// Which tiles sphere (f, r) can reach. A sphere crossing the eye's plane (|z| ≤ R) may project
// anywhere: every tile. One entirely behind it (z < −R) cannot be hit (t > epsilon ≥ 0 and
// every ray moves forward, D·(−w) = d > 0). R widens r by 32u(|f| + r), which covers the
// rounding of the rays (directions within a few u), of f, and of Δ = r² − |g|² (the packet
// solve's Δ ≥ 0 implies the exact miss distance is below r + ~6u|f|); the columns and rows are
// widened by a further pixel. Rows are kept as pixel rows for the kernel's per-vector test.
TileRect sphere_rect(double fx, double fy, double fz, double len, double r, double u, const Frame3& fr,
                     const PinholeCamera& cam, const ViewPlane& vp) noexcept {
    const double R = r + 32 * u * (len + r);
    // Centre relative to the eye: −f; camera coordinates (u, v, depth along −w).
    const double pu = -(fx * fr.u.x + fy * fr.u.y + fz * fr.u.z);
    const double pv = -(fx * fr.v.x + fy * fr.v.y + fz * fr.v.z);
    const double z = fx * fr.w.x + fy * fr.w.y + fz * fr.w.z;
    const TileRect none{0, -1, 0, -1, 0, -1};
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
        if (c0 > c1 || r0 > r1) return none;
    }
    return {c0 / kPinTileCols, c1 / kPinTileCols, r0 / kPinTileRows, r1 / kPinTileRows, r0, r1};
}

// No computed root of the sphere lies below this (docs/design.md §6's stable solve on unit-length
// directions, |D| ≤ 1 + 2u): the near root is c/q ≥ (|f|² − r² − 4u(|f|² + r²)) / (|d|(|f| + r)(1 + ku))
// ≥ ((|f| − r) − 4u(|f| + r)) / (1 + ku), and a far root is never below the near one. The
// margins 16u below are four times those terms. Rounded down to float for the sort.
float root_floor(double len, double r, double u) noexcept {
    const double low = ((len - r) - 16 * u * (len + r)) * (1 - 16 * u);
    return low < 0 ? -std::numeric_limits<float>::infinity() : float_below(low);
}

// Stable counting sort of the visible spheres into 4096 depth buckets of their keys (a bucket
// index is monotone in the key); each bucket's smallest key then stands for all of its entries,
// so the bounds are non-decreasing in the order and below every entry's own bound.
template <class T>
void depth_order(PinholeWork<T>& w, std::size_t n) {
    constexpr std::uint32_t kBuckets = 4096;
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < n; ++i)
        if (w.rects[i].tx0 <= w.rects[i].tx1 && std::isfinite(w.key[i])) lo = std::min(lo, w.key[i]), hi = std::max(hi, w.key[i]);
    const double scale = hi > lo ? (kBuckets - 1) / (double(hi) - double(lo)) : 0.0;
    auto bucket = [&](float k) -> std::uint32_t {
        if (!std::isfinite(k)) return 0;  // −inf: spheres around the eye come first
        return std::min<std::uint32_t>(std::uint32_t((double(k) - double(lo)) * scale), kBuckets - 1);
    };
    w.count.assign(kBuckets + 1, 0);
    w.bucket_low.assign(kBuckets, std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < n; ++i) {
        if (w.rects[i].tx0 > w.rects[i].tx1) continue;
        const std::uint32_t b = bucket(w.key[i]);
        ++w.count[b + 1];
        w.bucket_low[b] = std::min(w.bucket_low[b], w.key[i]);
    }
    for (std::uint32_t b = 0; b < kBuckets; ++b) w.count[b + 1] += w.count[b];
    w.order.resize(w.count[kBuckets]);
    w.fill.assign(w.count.begin(), w.count.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
        if (w.rects[i].tx0 > w.rects[i].tx1) continue;
        const std::uint32_t b = bucket(w.key[i]);
        w.order[w.fill[b]++] = std::uint32_t(i);
        w.key[i] = w.bucket_low[b];  // from here on the key is the bucket's bound
    }
}

}  // namespace

template <class T>
void prepare_pinhole_view(PinholeWork<T>& w, const SoaArrays<T>& a, const PinholeCamera& cam, const ViewPlane& vp,
                          const PinholeBasis<T>& b, int nx, int ny, bool binning) {
    const int cols = nx * kPinTileCols, rows = ny * kPinTileRows;
    w.xs.resize(std::size_t(cols)), w.ys.resize(std::size_t(rows));
    for (int c = 0; c < cols; ++c) w.xs[std::size_t(c)] = b.x_of(c);
    for (int r = 0; r < rows; ++r) w.ys[std::size_t(r)] = b.y_of(r);
    const std::size_t n = a.view.spheres.n;  // may include padding that never hits (r² = −inf)
    w.fx.resize(n), w.fy.resize(n), w.fz.resize(n), w.c.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const T fx = b.ex - a.cx[i], fy = b.ey - a.cy[i], fz = b.ez - a.cz[i];
        w.fx[i] = fx, w.fy[i] = fy, w.fz[i] = fz;
        w.c[i] = (fx * fx + fy * fy + fz * fz) - a.r2[i];
    }
    if (!binning) return;
    const Frame3 fr = pinhole_frame(cam);
    const double u = std::numeric_limits<T>::epsilon();
    w.rects.resize(n), w.key.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const bool real = a.r2[i] > T(0);  // the padding sphere is never listed
        const double fx = w.fx[i], fy = w.fy[i], fz = w.fz[i], r = a.r[i];
        const double len = std::sqrt(fx * fx + fy * fy + fz * fz);
        w.rects[i] = real ? sphere_rect(fx, fy, fz, len, r, u, fr, cam, vp) : TileRect{0, -1, 0, -1, 0, -1};
        w.key[i] = real ? root_floor(len, r, u) : 0.0f;
    }
    depth_order(w, n);
    PinholeTiled<T>& out = w.tiled;
    const std::size_t tiles = std::size_t(nx) * std::size_t(ny);
    auto visit = [&](const TileRect& d, auto&& fn) {
        for (int ty = d.ty0; ty <= d.ty1; ++ty)
            for (int tx = d.tx0; tx <= d.tx1; ++tx) fn(std::size_t(ty) * std::size_t(nx) + std::size_t(tx));
    };
    out.start.assign(tiles + 1, 0);
    for (const std::uint32_t i : w.order) visit(w.rects[i], [&](std::size_t k) { ++out.start[k + 1]; });
    for (std::size_t k = 0; k < tiles; ++k) out.start[k + 1] += out.start[k];
    const std::size_t total = out.start[tiles];
    for (auto* v : {&out.fx, &out.fy, &out.fz, &out.c, &out.r2, &out.lower, &out.id}) v->resize(total);
    out.row0.resize(total), out.row1.resize(total);
    w.fill.assign(out.start.begin(), out.start.end() - 1);
    for (std::size_t j = 0; j < w.order.size(); ++j) {
        const std::uint32_t i = w.order[j];
        visit(w.rects[i], [&](std::size_t k) {
            const std::uint32_t e = w.fill[k]++;
            out.fx[e] = w.fx[i], out.fy[e] = w.fy[i], out.fz[e] = w.fz[i], out.c[e] = w.c[i], out.r2[e] = a.r2[i];
            out.lower[e] = T(w.key[i]);
            out.id[e] = a.sid[i], out.row0[e] = w.rects[i].row0, out.row1[e] = w.rects[i].row1;
        });
    }
}

template void prepare_pinhole_view<float>(PinholeWork<float>&, const SoaArrays<float>&, const PinholeCamera&,
                                          const ViewPlane&, const PinholeBasis<float>&, int, int, bool);
template void prepare_pinhole_view<double>(PinholeWork<double>&, const SoaArrays<double>&, const PinholeCamera&,
                                           const ViewPlane&, const PinholeBasis<double>&, int, int, bool);

}  // namespace lanecast::detail
