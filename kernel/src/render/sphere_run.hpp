#pragma once
// The spheres one screen tile's kernel tries, as both cameras hand them over (docs/design.md
// §10, §13). What a camera's kernel reads per sphere differs (orthographic: cx, cy, zw − cz;
// pinhole: e − c and |f|² − r²), so a camera names its columns in a `Cols` struct: an
// enumeration of column indices that includes `lower` (a bound below every root of the sphere)
// and `id`, and `count`, the number of columns. The binning (tile_lists.hpp) and the render
// loop (tile_rows.hpp) are written once against it.
#include <cstddef>
#include <cstdint>

namespace lanecast::detail {

/// A run of spheres, in the order they must be tried: column k of sphere i is value[k][i]
/// (k a `Cols` index). Binned, row0[i]..row1[i] are the pixel rows sphere i can reach;
/// unbinned, both are null and never read.
template <class T, class Cols>
struct SphereRun {
    const T* value[Cols::count];
    const std::int32_t *row0, *row1;
    std::size_t n;
};

}  // namespace lanecast::detail
