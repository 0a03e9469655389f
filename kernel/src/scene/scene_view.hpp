#pragma once
// Plain pointer views of a scene's SoA arrays, handed to the per-ISA kernels. They hold no
// functions, so the ISA translation units share nothing the linker could merge across ISAs.
#include <cstddef>

namespace lanecast::detail {

/// Spheres: centre, radius, r², and the object id carried as T (object_id.hpp) so the
/// nearest-id reduction can use the same select as t.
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

struct Bvh;

/// What a kernel reads of a scene. With `bvh` set, the sphere arrays are in the BVH's leaf
/// order (not id order) and every query traverses the tree (bvh_traverse.hpp).
template <class T>
struct SceneView {
    SphereView<T> spheres;
    PlaneView<T> planes;
    T epsilon;
    const Bvh* bvh = nullptr;
};

}  // namespace lanecast::detail
