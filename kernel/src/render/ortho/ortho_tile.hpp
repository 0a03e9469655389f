#pragma once
// One screen tile of an orthographic render (rays o = (x, y, zw), d = (0, 0, −1)), as the
// tile kernel sees it: the spheres that can reach the tile, gathered into the tile's own
// SoA arrays in the order they must be tried, the planes, and where the answers go.
#include "render/sphere_run.hpp"
#include "scene/scene_view.hpp"

#include <cstdint>

namespace lanecast::detail {

/// What the orthographic kernel reads per sphere (sphere_run.hpp): the centre's x and y; fz =
/// zw − cz, the ray's z offset from the centre (shared by every pixel); r²; lower ≤ fz − r
/// (rounded down to float when binned), below every root of the sphere; the encoded id.
struct OrthoColumns {
    enum : int { cx, cy, fz, r2, lower, id, count };
};

template <class T>
struct OrthoTile {
    /// Binned, the tile's own run, front to back by `lower`; unbinned, all spheres, by id.
    SphereRun<T, OrthoColumns> spheres;
    PlaneView<T> planes;
    T epsilon, zw;
    // Pixel origins x per column and y per row of the whole frame (eq. 3.10).
    const T *xs, *ys;
    int hres, vres;
    int c0, r0, w, h;  ///< the tile: columns [c0, c0+w), rows [r0, r0+h); w ≤ 8
    // Frame-wide outputs, row-major with stride hres (row 0 = bottom); either may be null.
    double* t_out;
    std::int32_t* id_out;
    // Display bytes: when set, pixel (r, c) gets the 3 bytes at palette8 + 4 (id + 1)
    // (4-byte entries), at PNG row vres − 1 − r.
    const std::uint8_t* palette8;
    std::uint8_t* rgb8_out;
};

}  // namespace lanecast::detail
