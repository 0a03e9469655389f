#pragma once
// One screen tile of a pinhole render (docs/design.md §13), as the pinhole tile kernel sees it:
// the eye and camera basis (every ray starts at the eye), the spheres that can reach the tile
// with their eye-only terms hoisted once per view (f = e − c, |f|² − r²), the planes, and where
// the answers go.
#include "render/sphere_run.hpp"
#include "render/tile_shape.hpp"
#include "scene/scene_view.hpp"

#include <cstdint>

namespace lanecast::detail {

/// Pixels per pinhole tile: kTileCols columns (tile_shape.hpp) by 8 rows.
inline constexpr int kPinTileCols = kTileCols;
inline constexpr int kPinTileRows = 8;

/// What the pinhole kernel reads per sphere (sphere_run.hpp): f = e − c in T (fx, fy, fz: the
/// same subtraction the packet solve makes); c = (fx² + fy² + fz²) − r², in T, in that order;
/// r²; lower, binned only, below every root of the sphere; the encoded id.
struct PinholeColumns {
    enum : int { fx, fy, fz, c, r2, lower, id, count };
};

template <class T>
struct PinholeTile {
    /// Binned, the tile's own run, front to back by `lower`; unbinned, all spheres, by id.
    SphereRun<T, PinholeColumns> spheres;
    PlaneView<T> planes;
    T epsilon;
    T ex, ey, ez;                   ///< the eye
    T ux, uy, uz, vx, vy, vz;       ///< u and v
    T dwx, dwy, dwz;                ///< d·w
    const T *xs, *ys;               ///< view-plane x per column and y per row, padded to whole tiles
    int hres, vres;
    int c0, r0, w, h;               ///< the tile: columns [c0, c0+w), rows [r0, r0+h); w ≤ 8
    double* t_out;                  ///< frame-wide outputs as in OrthoTile; any may be null
    std::int32_t* id_out;
    const std::uint8_t* palette8;
    std::uint8_t* rgb8_out;
};

template <class T>
using PinholeTileFn = void (*)(const PinholeTile<T>&);

/// One ISA's pinhole tile kernels: [has planes][binned], stable formulation.
struct PinholeKernels {
    PinholeTileFn<float> f32[2][2];
    PinholeTileFn<double> f64[2][2];
};

}  // namespace lanecast::detail
