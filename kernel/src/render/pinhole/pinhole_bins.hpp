#pragma once
// Per-view work of a pinhole render (docs/design.md §13): the eye-only terms of every sphere
// (f = e − c, |f|² − r², computed once per view), a lower bound of its roots (|f| − r, widened
// for rounding), and its projected-sphere binning into screen tiles, front to back.
#include "common/aligned_vector.hpp"
#include "render/ortho/ortho_bins.hpp"
#include "render/pinhole/pinhole_basis.hpp"
#include "render/pinhole/pinhole_tile.hpp"
#include "scene/scene_impl.hpp"

#include <cstdint>
#include <vector>

namespace lanecast::detail {

/// Tiles' spheres, concatenated: tile k owns entries [start[k], start[k + 1]). A render thread
/// fills one tile row's tiles into its own (bins.hpp's scheme), reused from row to row.
template <class T>
struct PinholeTiled {
    std::vector<std::uint32_t> start;
    AlignedVector<T> fx, fy, fz, c, r2, lower, id;
    std::vector<std::int32_t> row0, row1;
};

/// One sphere as the binning carries it: its eye terms, root bound (once sorted, its depth
/// bucket's), id and tiles.
template <class T>
struct PinholeEntry {
    T fx, fy, fz, c, r2, lower, id;
    TileRect rect;
};

/// Everything a pinhole render derives from the view, reused between renders (per thread).
template <class T>
struct PinholeWork {
    AlignedVector<T> xs, ys;                 ///< view-plane x per column, y per row, padded to whole tiles
    AlignedVector<T> fx, fy, fz, c;          ///< unbinned: per sphere, id order
    std::vector<PinholeEntry<T>> by_id;      ///< binned: per sphere, id order
    std::vector<float> key;                  ///< binned: per sphere, a lower bound of its roots (rounded down)
    std::vector<std::uint32_t> order;        ///< the depth order of the visible spheres
    std::vector<std::uint32_t> count;        ///< per chunk and depth bucket: its count, then its next slot
    std::vector<float> bucket_low;           ///< per chunk and bucket: the least key (chunk 0's: over all)
    std::vector<PinholeEntry<T>> entry;      ///< per visible sphere, depth order
    std::vector<PinholeEntry<T>> row_entry;  ///< per tile row, the entries reaching it, depth order
    std::vector<std::uint32_t> tile_count;   ///< per chunk of `entry` and tile: its entries
    std::vector<std::uint32_t> row_cursor;   ///< per chunk and tile row: its count, then its next slot
    std::vector<std::uint32_t> row_start;    ///< per tile row: where its list starts in row_entry
    std::vector<std::uint32_t> tile_start;   ///< per tile: where its list would start, rows concatenated
    std::vector<PinholeTiled<T>> rows;       ///< per render thread: the tile row it is on
};

/// Fills xs, ys for the view and, unbinned, fx, fy, fz, c; binned, the tile rows' lists, and
/// sizes `rows` for `threads` render threads. The grid is nx × ny tiles of kPinTileCols ×
/// kPinTileRows. The per-sphere passes run on up to `threads` threads, each over a contiguous
/// chunk; the lists do not depend on the count.
template <class T>
void prepare_pinhole_view(PinholeWork<T>& w, const SoaArrays<T>& a, const PinholeCamera& cam, const ViewPlane& vp,
                          const PinholeBasis<T>& b, int nx, int ny, bool binning, int threads);

/// Binned: tile row `ty`'s tiles, tx = 0..nx−1, as tiles 0..nx−1 of `out` (one of w.rows), front
/// to back. Rows may be filled concurrently into different `out`.
template <class T>
void fill_pinhole_row(const PinholeWork<T>& w, int nx, int ty, PinholeTiled<T>& out) noexcept;

}  // namespace lanecast::detail
