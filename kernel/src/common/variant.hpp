#pragma once
// The variants a kernel is compiled in (docs/design.md §3): which objects the scene holds and
// which sphere formulation it uses. Kernels branch on them with `if constexpr`, so a scene
// without planes never runs plane code; the per-ISA tables hold one entry per variant.

namespace lanecast::detail {

/// Compile-time features of a kernel variant (bvh-style flags, combined with `|`).
enum Feature : unsigned {
    kSpheres = 1u,   ///< the scene holds spheres
    kPlanes = 2u,    ///< the scene holds planes
    kTextbook = 4u,  ///< Listing 3.6 instead of the stable solve
};
inline constexpr unsigned kVariantCount = 8;

}  // namespace lanecast::detail
