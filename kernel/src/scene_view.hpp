#pragma once
// Plain pointer views of a scene's SoA arrays, handed to the per-ISA kernels. They hold no
// functions, so the ISA translation units share nothing the linker could merge across ISAs.
#include <cstddef>

namespace lanecast::detail {

/// Spheres: centre, radius, r², and the object id stored as T (exact: ids < 2^24 for float)
/// so the nearest-id reduction can use the same select as t.
template <class T>
struct SphereView {
    const T *cx, *cy, *cz, *r, *r2, *id;
    std::size_t n;
};

/// Planes in point–normal form, unit normals.
template <class T>
struct PlaneView {
    const T *px, *py, *pz, *nx, *ny, *nz, *id;
    std::size_t n;
};

template <class T>
struct SceneView {
    SphereView<T> spheres;
    PlaneView<T> planes;
    T epsilon;
};

}  // namespace lanecast::detail
