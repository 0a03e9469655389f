#pragma once
// Per-view work of a pinhole render (docs/design.md §13): the eye-only terms of every sphere
// (f = e − c, |f|² − r², computed once per view), a lower bound of its roots (|f| − r, widened
// for rounding), and its projected-sphere binning into screen tiles, front to back.
#include "common/aligned_vector.hpp"
#include "render/pinhole/pinhole_basis.hpp"
#include "render/pinhole/pinhole_tile.hpp"
#include "render/tile_lists.hpp"
#include "scene/scene_impl.hpp"

#include <cstdint>
#include <vector>

namespace lanecast::detail {

/// Everything a pinhole render derives from the view, reused between renders (per thread).
template <class T>
struct PinholeWork {
    using Entry = TileEntry<T, PinholeColumns>;
    AlignedVector<T> xs, ys;           ///< view-plane x per column, y per row, padded to whole tiles
    AlignedVector<T> fx, fy, fz, c;    ///< unbinned: per sphere, id order
    std::vector<Entry> by_id;          ///< binned: per sphere, id order (`lower` still 0)
    std::vector<float> key;            ///< binned: per sphere, a lower bound of its roots (rounded down)
    std::vector<std::uint32_t> order;  ///< the depth order of the visible spheres
    std::vector<std::uint32_t> count;  ///< per chunk and depth bucket: its count, then its next slot
    std::vector<float> bucket_low;     ///< per chunk and bucket: the least key (chunk 0's: over all)
    RowLists<T, PinholeColumns> lists;                ///< the tile rows' lists, depth order
    std::vector<TileLists<T, PinholeColumns>> rows;  ///< per render thread: the tile row it is on
};

/// Fills xs, ys for the view and, unbinned, fx, fy, fz, c; binned, the tile rows' lists, and
/// sizes `rows` for `threads` render threads. The grid's tiles are kPinTileCols ×
/// kPinTileRows. The per-sphere passes run on up to `threads` threads, each over a contiguous
/// chunk; the lists do not depend on the count. A binned render then fills each tile row with
/// fill_tiles(w.lists, ...) (tile_lists.hpp): its tiles front to back.
template <class T>
void prepare_pinhole_view(PinholeWork<T>& w, const SoaArrays<T>& a, const PinholeCamera& cam, const ViewPlane& vp,
                          const PinholeBasis<T>& b, const TileGrid& grid, bool binning, int threads);

}  // namespace lanecast::detail
