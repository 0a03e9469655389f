#pragma once
// Per-view binning of spheres into screen tiles for orthographic renders (DESIGN.md §10).
// A sphere can only be hit by rays whose origins fall inside its projected disk, so each
// sphere is listed in the tiles its disk's bounding box touches (plus a margin that covers
// rounding), with a counting sort: one count pass, a prefix sum, one fill pass.
#include <cstdint>
#include <vector>

namespace lanecast::detail {

struct TileGrid {
    int hres, vres;
    int tile_w, tile_h;  ///< pixels per tile
    int nx, ny;          ///< tiles across and up
};

/// Sphere indices (into the scene's sphere arrays) per tile: tile k owns
/// items[start[k] .. start[k+1]), in ascending sphere index (= id) order.
struct Bins {
    std::vector<std::uint32_t> start;
    std::vector<std::uint32_t> items;
};

/// The projected disk of each sphere as an inclusive pixel rectangle; spheres that cannot be
/// hit by this view (outside the window, or behind the plane: fz + r <= epsilon) get an empty one.
struct DiskRect {
    int c0, c1, r0, r1;
};

/// Fills `bins` for the rectangles `rects` (one per sphere).
void bin_spheres(const TileGrid& grid, const std::vector<DiskRect>& rects, Bins& bins);

}  // namespace lanecast::detail
