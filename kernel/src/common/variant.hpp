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

/// How one walk over the objects runs, chosen at compile time and named at the call:
/// `traverse<F, Walk{.paired = true, .any_hit = true}>`.
struct Walk {
    bool paired = false;   ///< 16-lane float: lanes 2l, 2l + 1 hold ray l against two objects (Fetch)
    bool ortho = false;    ///< d = (0, 0, −1): the divide-free solve of ortho_solve.hpp
    bool any_hit = false;  ///< occlusion: whether some root lies in the interval (docs/design.md §14)
    bool count = false;    ///< BVH walks tally their visits (bvh_counts.hpp; the benchmarks only)
};

}  // namespace lanecast::detail
