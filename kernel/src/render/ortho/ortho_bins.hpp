#pragma once
// Per-view binning of spheres into screen tiles for orthographic renders (docs/design.md §10).
// A sphere can only be hit by rays whose origins fall inside its projected disk, so each
// sphere is listed in the tiles its disk's bounding box touches (plus a margin that covers
// rounding). Spheres are read in the scene's cached front-to-back order (ortho_order.hpp) and
// distributed into tile rows and then tiles by the counting sorts of tile_lists.hpp, which
// keep that order.
#include "common/rounding.hpp"
#include "render/ortho/ortho_tile.hpp"
#include "render/tile_lists.hpp"
#include "render/tile_shape.hpp"

#include <cstddef>

namespace lanecast::detail {

/// Rows of an orthographic tile (kTileCols columns, tile_shape.hpp). Smaller tiles list each
/// small sphere in more tiles; larger ones test more spheres per vector.
inline constexpr int kTileRows = 16;

/// The view and the scene's sphere arrays (all of length n), nearly front to back (OrthoOrder).
template <class T>
struct BinInput {
    const T *cx, *cy, *cz, *r, *r2, *id;
    std::size_t n;
    double pixel_size, zw;
    int hres, vres;
    T epsilon;
};

/// First stage, using up to `threads` threads: every sphere's entry (its OrthoColumns, `lower`
/// = fz − r rounded down to float) and tiles, in the order of `in`, and the tile rows' lists.
template <class T>
void bin_rows(const TileGrid& grid, const BinInput<T>& in, int threads, RowLists<T, OrthoColumns>& lists);

/// Second stage, for tile row `ty` (fill_tiles), then the camera's own step: each entry's
/// `lower` becomes the minimum, over it and the entries after it in its tile, of fz − r
/// rounded down to float. Lists are then sorted by `lower`, and no root of an entry or of any
/// later one lies below it (what the tile kernel's early exit needs). The lists do not depend
/// on the number of threads.
template <class T>
void fill_row(const TileGrid& grid, const RowLists<T, OrthoColumns>& lists, int ty,
              TileLists<T, OrthoColumns>& out) noexcept;

}  // namespace lanecast::detail
