#pragma once
// One screen tile of a pinhole render (docs/design.md §13), as the pinhole tile kernel sees it:
// the eye and camera basis (every ray starts at the eye), the spheres that can reach the tile
// with their eye-only terms hoisted once per view (f = e − c, |f|² − r²), the planes, and where
// the answers go.
#include "render/tile_shape.hpp"
#include "scene/scene_view.hpp"

#include <cstdint>

namespace lanecast::detail {

/// Pixels per pinhole tile: kTileCols columns (tile_shape.hpp) by 8 rows.
inline constexpr int kPinTileCols = kTileCols;
inline constexpr int kPinTileRows = 8;

template <class T>
struct PinholeTile {
    // Spheres: binned, the tile's own run front to back by `lower`; unbinned, all, by id.
    const T *fx, *fy, *fz;  ///< f = e − c in T (the same subtraction the packet solve makes)
    const T *c;             ///< (fx² + fy² + fz²) − r², in T, in that order
    const T *r2;
    const T *lower;         ///< binned: no root of the entry's sphere is below this
    const T *id;
    const std::int32_t *row0, *row1;  ///< binned: the pixel rows the sphere's projection can reach
    std::size_t ns;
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
