#pragma once
// Per-view binning of spheres into screen tiles for orthographic renders (docs/design.md §10).
// A sphere can only be hit by rays whose origins fall inside its projected disk, so each
// sphere is listed in the tiles its disk's bounding box touches (plus a margin that covers
// rounding). Spheres are first ordered front to back by a radix sort of their lower bounds,
// then distributed by a counting sort (count, prefix sum, fill), which keeps that order: every
// tile's list comes out front to back, and is written straight into the tile's own SoA run.
#include "aligned_vector.hpp"

#include <cstdint>
#include <vector>

namespace lanecast::detail {

/// Pixels per tile, chosen by measurement (README, Performance): 8 columns (one packet row)
/// by 16 rows. Smaller tiles list each small sphere in more tiles; larger ones test more
/// spheres per vector.
inline constexpr int kTileCols = 8;
inline constexpr int kTileRows = 16;

struct TileGrid {
    int nx, ny;  ///< tiles across and up
};

/// The tiles a sphere's projected disk can reach, inclusive (empty: tx0 > tx1), and its pixel rows.
struct TileRect {
    int tx0, tx1, ty0, ty1;
    std::int32_t row0, row1;
};

/// Every tile's spheres, concatenated: tile k owns entries [start[k], start[k + 1]).
template <class T>
struct TiledSpheres {
    std::vector<std::uint32_t> start;
    AlignedVector<T> cx, cy, fz, r2, lower, id;
    std::vector<std::int32_t> row0, row1;
};

/// Per-sphere inputs of the binning, all of length n.
template <class T>
struct BinInput {
    const T *cx, *cy, *fz, *r2, *id;
    const float* key;  ///< a lower bound of any root, rounded down to float (the sort key)
    const TileRect* rect;
    std::size_t n;
};

/// Reusable buffers of the binning (radix sort, fill cursors).
struct BinScratch {
    std::vector<std::uint32_t> order, tmp, bits, fill;
};

/// Fills `out`; each entry's `lower` is its sort key, so lists are sorted by `lower`.
template <class T>
void bin_spheres(const TileGrid& grid, const BinInput<T>& in, BinScratch& scratch, TiledSpheres<T>& out);

/// The largest float <= x (x finite).
[[nodiscard]] float float_below(double x) noexcept;

}  // namespace lanecast::detail
