#pragma once
// Per-view work of a pinhole render (docs/design.md §13): the eye-only terms of every sphere
// (f = e − c, |f|² − r², computed once per view), a lower bound of its roots (|f| − r, widened
// for rounding), and its projected-sphere binning into screen tiles, front to back.
#include "aligned_vector.hpp"
#include "bins.hpp"
#include "pinhole_basis.hpp"
#include "pinhole_tile.hpp"
#include "scene_impl.hpp"

#include <cstdint>
#include <vector>

namespace lanecast::detail {

/// Every tile's spheres, concatenated: tile k owns entries [start[k], start[k + 1]).
template <class T>
struct PinholeTiled {
    std::vector<std::uint32_t> start;
    AlignedVector<T> fx, fy, fz, c, r2, lower, id;
    std::vector<std::int32_t> row0, row1;
};

/// Everything a pinhole render derives from the view, reused between renders (per thread).
template <class T>
struct PinholeWork {
    AlignedVector<T> xs, ys;          ///< view-plane x per column, y per row, padded to whole tiles
    AlignedVector<T> fx, fy, fz, c;   ///< per sphere, id order
    std::vector<float> key;           ///< per sphere: a lower bound of its roots (rounded down)
    std::vector<TileRect> rects;      ///< per sphere: the tiles its projection can reach
    std::vector<std::uint32_t> order, count, fill;
    std::vector<float> bucket_low;
    PinholeTiled<T> tiled;
};

/// Fills xs, ys, fx, fy, fz, c for the view (always) and, when `binning`, key, rects and tiled.
/// The grid is nx × ny tiles of kPinTileCols × kPinTileRows.
template <class T>
void prepare_pinhole_view(PinholeWork<T>& w, const SoaArrays<T>& a, const PinholeCamera& cam, const ViewPlane& vp,
                          const PinholeBasis<T>& b, int nx, int ny, bool binning);

}  // namespace lanecast::detail
