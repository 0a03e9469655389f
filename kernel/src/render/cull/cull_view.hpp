#pragma once
// What a culled render hands its per-ISA kernels (docs/design.md §10, §13): the scene's sphere
// arrays in the BVH's leaf order and the tree, the view of either camera, the constants of the
// conservative box projection, and where the answers go. Plain data: no SIMD types, so the ISA
// translation units share nothing the linker could merge.
#include "bvh/bvh.hpp"
#include "render/hit_targets.hpp"
#include "render/pinhole/pinhole_basis.hpp"
#include "scene/scene_view.hpp"

#include <lanecast/render.hpp>

#include <cstdint>

namespace lanecast::detail {

/// Pixels per culled tile (both cameras): one 8-ray packet row wide, 8 rows. A region is a
/// block of up to kCullRegionTiles × kCullRegionTiles tiles (64 × 64 pixels); the render's
/// threads take regions in turn. Larger regions project each node and leaf once for more tiles;
/// 64 × 64 keeps a region's rays and depths (~150 KB in float) in L2.
inline constexpr int kCullTileCols = 8;
inline constexpr int kCullTileRows = 8;
inline constexpr int kCullRegionTiles = 8;

/// A child box's projection, computed in float, rounded outward (node_project.hpp): the view's
/// box pad, and for the pinhole camera the eye and basis rounded to float, pixels per unit of
/// slope (d·zoom / s), the pixel-centre offsets, and the slope margin of the rays' rounding.
struct BoxProjection {
    float pad;
    float e[3], u[3], v[3], w[3];
    float per_slope, hc, vc, ray_slack;
    float inv_s, zw;  ///< orthographic: 1/s and the view plane's z
};

template <class T>
struct CullView {
    const Bvh* bvh;
    const T *cx, *cy, *cz, *r, *r2, *id;  ///< spheres, leaf order
    PlaneView<T> planes;
    T epsilon;
    int hres, vres;
    int nx, ny;        ///< tiles across and up (kCullTileCols × kCullTileRows)
    const T *xs, *ys;  ///< per column / row, padded to whole tiles: the orthographic origins, or the pinhole view-plane x, y
    T zw;              ///< orthographic
    double window;     ///< orthographic: s(hres + vres), the extent of the origins (the binning's reach)
    double per;        ///< pixels per unit of view-plane (pinhole: zoom / s) or origin (1 / s) coordinate
    double hc, vc;     ///< hres/2 − 0.5 and vres/2 − 0.5: the centre's pixel coordinates
    PinholeBasis<T> basis;  ///< pinhole: the rays' eye and basis
    Frame3 frame;           ///< pinhole: the basis in double, for the frustum planes
    double distance;        ///< pinhole: d
    BoxProjection box;
    HitTargets out;
    std::uint8_t* tested;  ///< when set: tested[k] = 1 for each sphere (leaf position k) solved
};

/// What one thread's regions touched (summed into RenderStats).
struct CullCounters {
    std::uint64_t nodes = 0, leaves = 0, sphere_tiles = 0;
};

/// Renders region `region` (block row region / blocks_per_row, block column region %
/// blocks_per_row) completely: its pixels' t, id and bytes are written. `scratch`: the calling
/// thread's region state, CullKernels::bytes of it, 64-byte aligned (a region's rays and depths
/// are a few hundred KB: the heap, not a host thread's stack).
template <class T>
using CullFn = void (*)(const CullView<T>&, int region, void* scratch, CullCounters&);

}  // namespace lanecast::detail

namespace lanecast::detail {

/// One ISA's culled-region kernels, [pinhole][has planes] (render/cull/cull_walk.hpp).
struct CullKernels {
    CullFn<float> f32[2][2];
    CullFn<double> f64[2][2];
    std::size_t bytes_f32, bytes_f64;  ///< the scratch each precision's kernels need
};

}  // namespace lanecast::detail
