#pragma once
// Per-view binning of spheres into screen tiles for orthographic renders (docs/design.md §10).
// A sphere can only be hit by rays whose origins fall inside its projected disk, so each
// sphere is listed in the tiles its disk's bounding box touches (plus a margin that covers
// rounding). Spheres are read in the scene's cached front-to-back order (ortho_order.hpp)
// and distributed by counting sorts (count, prefix sum, fill), which keep that order: first
// into tile rows (few cursors, cheap), then — inside the parallel render loop, by the thread
// that renders the row, while its spheres are in cache — into the row's tiles, each tile's
// list written straight into its own SoA run. The per-sphere pass runs on the render's
// threads, each over a contiguous chunk of the order with its own counts; a row's list is the
// chunks' runs in chunk order, i.e. the order itself, whatever the number of threads.
#include "common/aligned_vector.hpp"
#include "common/rounding.hpp"
#include "render/tile_shape.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace lanecast::detail {

/// Rows of an orthographic tile (kTileCols columns, tile_shape.hpp). Smaller tiles list each
/// small sphere in more tiles; larger ones test more spheres per vector.
inline constexpr int kTileRows = 16;

/// Below this many spheres the per-sphere binning passes stay on the calling thread: waking a
/// second thread costs more than the passes themselves (measured: chapter3-opener's 35 spheres).
inline constexpr std::size_t kParallelBinFrom = 4096;

struct TileGrid {
    int nx, ny;  ///< tiles across and up
};

/// The tiles a sphere's projected disk can reach, inclusive (empty: tx0 > tx1), and its pixel rows.
struct TileRect {
    int tx0, tx1, ty0, ty1;
    std::int32_t row0, row1;
};

/// Tiles' spheres, concatenated: tile k owns entries [start[k], start[k + 1]).
template <class T>
struct TiledSpheres {
    std::vector<std::uint32_t> start;
    AlignedVector<T> cx, cy, fz, r2, lower, id;
    std::vector<std::int32_t> row0, row1;
};

/// The view and the scene's sphere arrays (all of length n), nearly front to back (OrthoOrder).
template <class T>
struct BinInput {
    const T *cx, *cy, *cz, *r, *r2, *id;
    std::size_t n;
    double pixel_size, zw;
    int hres, vres;
    T epsilon;
};

/// One sphere as the binning carries it: what the tile kernel reads, and where it reaches.
template <class T>
struct BinEntry {
    T cx, cy, fz, r2, lower, id;  ///< lower: fz − r rounded down to float
    std::int32_t tx0, tx1, ty0, ty1, row0, row1;
};

/// The first stage's results and buffers: per position in the order, its entry; per chunk of
/// the order, its count per tile and per tile row (then its cursor per row); per tile row, the
/// entries of the spheres that reach it, in order; per tile, where its list starts if all
/// rows were concatenated (`start`); and the most entries any tile row has.
template <class T>
struct BinScratch {
    std::vector<BinEntry<T>> entry, row_entry;
    std::vector<std::uint32_t> count, row_count, row_start, start;
    std::size_t row_max = 0;
};

/// First stage, using up to `threads` threads: every sphere's tiles, the tiles' counts and the
/// tile rows' lists of spheres.
template <class T>
void bin_rows(const TileGrid& grid, const BinInput<T>& in, int threads, BinScratch<T>& scratch);

/// Second stage, for tile row `ty` (rows may be filled concurrently, into different `out`):
/// the row's tiles tx = 0..nx−1 as tiles 0..nx−1 of `out`, whose `start` must hold nx + 1
/// entries and its arrays at least scratch.row_max (reused from row to row, so a row's spheres
/// are still in cache when the tile kernel reads them). Each entry's `lower` is the minimum, over it and the
/// entries after it in its tile, of fz − r rounded down to float: lists are sorted by `lower`,
/// and no root of an entry or of any later one lies below it (what the tile kernel's early
/// exit needs). The lists do not depend on the number of threads.
template <class T>
void fill_row(const TileGrid& grid, const BinScratch<T>& scratch, int ty, TiledSpheres<T>& out) noexcept;

/// Chunk c of n items cut into `chunks` contiguous, nearly equal chunks: [first, end).
[[nodiscard]] inline std::pair<std::size_t, std::size_t> chunk_of(std::size_t n, int chunks, int c) noexcept {
    return {n * std::size_t(c) / std::size_t(chunks), n * std::size_t(c + 1) / std::size_t(chunks)};
}

/// From per-chunk tile counts `count[c·tiles + k]` (tiles = rows of nx): `start[k]` (tiles + 1
/// entries) = the entries of all tiles before k. Returns the most entries of any tile row.
std::size_t tile_starts(const std::vector<std::uint32_t>& count, int chunks, std::size_t nx,
                        std::vector<std::uint32_t>& start);

/// Per-chunk row counts `cursor[c·rows + ty]` become each chunk's first slot in the rows'
/// concatenated lists, where row ty lists chunk 0's entries, then chunk 1's, ...;
/// `row_start[ty]` (rows + 1 entries) = where row ty's list begins. Returns the total.
std::uint32_t row_cursors(std::vector<std::uint32_t>& cursor, int chunks, std::size_t rows,
                          std::vector<std::uint32_t>& row_start);

}  // namespace lanecast::detail
