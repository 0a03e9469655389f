#pragma once
// The shape of a screen tile and of a vector of pixels in it, both cameras (docs/design.md §10,
// §13). A tile is 8 columns wide, one 8-ray packet row; a vector of W lanes covers W pixels,
// as many columns as fit in the tile's width and as many rows as that leaves (16-lane float on
// AVX-512: 2 rows × 8 columns, so the whole register works on every tile row pair).

namespace lanecast::detail {

/// Columns of a tile (both cameras).
inline constexpr int kTileCols = 8;

/// Columns and rows of pixels one W-lane vector covers, and vectors per tile row.
template <int W>
struct VectorShape {
    static constexpr int cols = W >= kTileCols ? kTileCols : W;
    static constexpr int rows = W / cols;
    static constexpr int per_tile_row = kTileCols / cols;
};

}  // namespace lanecast::detail
