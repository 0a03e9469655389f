#pragma once
// Single-ray traversal of the 8-wide BVH (bvh.hpp): the 8 child boxes of a node against one
// ray in one vector per slab, children visited near to far (an occlusion query: in any order),
// culled by the current nearest t;
// leaves are W spheres per vector with the same solve as the brute-force loop, so t is the
// same bit for bit. The traversal order is not id order: exact ties go to the lower id.
//
// Why no hit is lost (docs/design.md §12). The sphere solves accept rays that pass slightly
// outside the exact sphere (rounding of Δ), and place the hit point slightly off it; both
// errors are below K·u·(|f| + r), f = o − c (stable and orthographic solves; textbook's
// cancellation in b² − 4ac admits u·|f|²/r). Each box is therefore widened per ray by
//   pad = (8 u_float + 64 u_T)(S + M)  [+ 64 u_T (S + M)² / r_min for textbook],
// S = |ox| + |oy| + |oz| ≥ |o|, M = max |cx| + |cy| + |cz| + r ≥ |c| + r ≥ |f| + r − |o|,
// where the 8 u_float also covers the float boxes and the slab arithmetic. Slabs use the
// near/far plane by the sign of d (−0 counts as negative, matching 1/−0 = −inf); a 0·inf
// NaN (d component 0, origin on the plane) is ignored by the NaN-dropping min/max, which
// leaves that slab unbounded; the far distance is widened by 1 + 2γ₃ (Ize 2013, "Robust BVH
// Ray Traversal"). A box is skipped only if its (padded) entry lies beyond the nearest t or
// its exit at or before tmin.
#include "bvh/bvh.hpp"
#include "bvh/bvh_counts.hpp"
#include "bvh/bvh_stack.hpp"
#include "bvh/float_pad.hpp"
#include "common/set_bits.hpp"
#include "common/rounding.hpp"
#include "query/traverse.hpp"

#include <immintrin.h>

#include <cmath>
#include <limits>
#include <type_traits>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// The vector that holds a node's 8 float slab values: one 8-lane vector where the ISA has
/// one (AVX2, AVX-512), else two halves.
template <class Arch>
using BoxArch = std::conditional_t<(xsimd::batch<float, Arch>::size >= 8), xsimd::avx2, Arch>;

/// One ray in the boxes' float space. Double directions beyond 2^±60 are scaled by 2^−e
/// first (exact) so that their float reciprocals stay finite; then t_box = t·2^e. The origin
/// is shifted by ±pad per slab side, the pad grown by 2^−22 relative so that rounding the
/// shifted origin to float cannot undo it.
struct BoxRay {
    float o_lo[3], o_hi[3];  ///< tested against lower planes / upper planes
    float inv[3];
    int near[3];             ///< index of the near plane per axis (0..2 lower, 3..5 upper)
    double to_box;           ///< 2^e
    bool all;                ///< the pad or a shifted origin is not finite: visit every leaf
};

/// Whether a shifted origin stayed in float's range. One that did not (a double origin beyond
/// it, or a float one within a pad of FLT_MAX) would make ∞ − ∞ slab terms, which the box test
/// drops, so that an empty slot (planes ±inf) could be kept: such a ray visits every child
/// that is not empty instead (BoxRay::all).
inline bool box_origin_finite(float lo, float hi) noexcept {
    return std::fabs(lo) <= 3.4028235e38f && std::fabs(hi) <= 3.4028235e38f;
}

template <class T>
BoxRay box_ray(const T o[3], const T d[3], double pad) noexcept {
    BoxRay b{};
    b.to_box = 1;
    int e = 0;
    if constexpr (sizeof(T) > sizeof(float)) {
        const double m = std::fmax(std::fabs(d[0]), std::fmax(std::fabs(d[1]), std::fabs(d[2])));
        if (!(m >= 0x1p-60 && m <= 0x1p60)) e = std::ilogb(m), b.to_box = std::ldexp(1.0, e);
    }
    b.all = !(pad <= 1e38);
    for (int a = 0; a < 3; ++a) {
        const double db = e == 0 ? double(d[a]) : std::ldexp(double(d[a]), -e);
        const double grown = pad + 0x1p-22 * (std::fabs(double(o[a])) + pad);
        b.inv[a] = 1.0f / float(db);  // float(±0) = ±0: ±inf, the sign by the direction's
        b.o_lo[a] = float(double(o[a]) + grown);
        b.o_hi[a] = float(double(o[a]) - grown);
        b.near[a] = std::signbit(db) ? a + 3 : a;
        b.all = b.all || !box_origin_finite(b.o_lo[a], b.o_hi[a]);
    }
    return b;
}

/// One float ray in box space, without double arithmetic (query_box_ray for T = float).
inline BoxRay float_query_box_ray(const Bvh& bvh, unsigned textbook, const float o[3], const float d[3]) noexcept {
    BoxRay b{};
    b.to_box = 1;
    const float ax = std::fabs(o[0]), ay = std::fabs(o[1]), az = std::fabs(o[2]);
    const float pad = textbook != 0 ? float_box_pad<kTextbook>(bvh, ax, ay, az) : float_box_pad<0u>(bvh, ax, ay, az);
    b.all = !(pad <= 1e38f);
    for (int a = 0; a < 3; ++a) {
        const float grown = float_grown(std::fabs(o[a]), pad);
        b.inv[a] = 1.0f / d[a];
        b.o_lo[a] = o[a] + grown;
        b.o_hi[a] = o[a] - grown;
        b.near[a] = std::signbit(d[a]) ? a + 3 : a;
        b.all = b.all || !box_origin_finite(b.o_lo[a], b.o_hi[a]);
    }
    return b;
}

/// The box-space ray of one query ray: origin `o` (caller's units), direction `d` (the lane's,
/// after rescale_lanes), each box widened by the pad of the bound above. Float rays stay in
/// float (float_query_box_ray).
template <class T, unsigned F>
inline BoxRay query_box_ray(const Bvh& bvh, const T o[3], const T d[3]) noexcept {
    if constexpr (std::is_same_v<T, float>) {
        return float_query_box_ray(bvh, F & kTextbook, o, d);
    } else {
        const double uf = 0x1p-24, ut = std::numeric_limits<T>::epsilon() / 2;
        const double reach = std::fabs(double(o[0])) + std::fabs(double(o[1])) + std::fabs(double(o[2])) + bvh.extent;
        double pad = (8 * uf + 64 * ut) * reach;
        if constexpr ((F & kTextbook) != 0) pad += 64 * ut * reach * (reach / bvh.min_radius);
        return box_ray(o, d, pad);
    }
}

/// A ray's t as a box-space bound, rounded down (`below`) or up: t·BoxRay::to_box in float. A
/// float ray's box units are its own (to_box = 1), and a float rounds to itself.
template <class T>
inline float box_bound_below(T t, double to_box) noexcept {
    if constexpr (std::is_same_v<T, float>) return t; else return float_below(double(t) * to_box);
}
template <class T>
inline float box_bound_above(T t, double to_box) noexcept {
    if constexpr (std::is_same_v<T, float>) return t; else return float_above(double(t) * to_box);
}

/// Lane l of `m` as bit l (movemask where the ISA has it).
template <class A>
inline unsigned lane_bits(xsimd::batch_bool<float, A> m) noexcept {
    if constexpr (std::is_same_v<A, xsimd::avx2>) {
        return unsigned(_mm256_movemask_ps(m));
    } else if constexpr (std::is_base_of_v<xsimd::sse2, A>) {
        return unsigned(_mm_movemask_ps(m));
    } else {
        return Simd<float, A>::bits(m);
    }
}

/// The factor 1 + 2γ₃ that widens a slab exit (Ize 2013): the box tests' one rounding bound.
inline constexpr float kExitWiden = 1.0f + 2.0f * (3.0f * 0x1p-24f) / (1.0f - 3.0f * 0x1p-24f);

/// The verdict on children [k, k + N) from their slab entry `lo` and exit `hi`: the exit is
/// widened by 1 + 2γ₃ (Ize 2013); a child is kept (its bit set, shifted by k) iff entry <= exit,
/// entry <= best and exit > tmin. The entries go to `t_near + k`.
template <class Arch>
inline unsigned slab_verdict(xsimd::batch<float, BoxArch<Arch>> lo, xsimd::batch<float, BoxArch<Arch>> hi,
                             float tmin_box, float best_box, float* t_near, int k) noexcept {
    using F = xsimd::batch<float, BoxArch<Arch>>;
    const F far = hi * F(kExitWiden);
    const auto keep = (lo <= far) & (lo <= F(best_box)) & (far > F(tmin_box));
    lo.store_aligned(t_near + k);
    return lane_bits<BoxArch<Arch>>(keep) << k;
}

/// The children of `nd` that are not empty slots. No box test keeps an empty slot: its lower
/// planes are +inf and its upper −inf, so every ray's entry is +inf and its exit −inf (whatever
/// the signs of the direction; no NaN, as the shifted origins are finite, box_origin_finite).
/// Only a ray with BoxRay::all, which visits every child, needs this.
inline unsigned occupied_children(const BvhNode& nd) noexcept {
    unsigned out = 0;
    for (int c = 0; c < kBvhWidth; ++c)
        if (nd.count[c] != 0 || nd.box[0][c] != INFINITY) out |= 1u << c;
    return out;
}

/// Bit c set iff child c of `nd` may hold a hit with tmin < t <= best; `t_near` gets the
/// entry distances (box units). Always inlined: called once per node visited, its call was 17 %
/// of an incoherent stream at 10^4 spheres (AVX-512).
template <class Arch>
[[gnu::always_inline]] inline unsigned node_hits(const BvhNode& nd, const BoxRay& r, float tmin_box, float best_box,
                          float* t_near) noexcept {
    using F = xsimd::batch<float, BoxArch<Arch>>;
    constexpr int N = int(F::size);
    unsigned bits = 0;
    for (int k = 0; k < kBvhWidth; k += N) {
        F lo = F(-INFINITY), hi = F(INFINITY);
        for (int a = 0; a < 3; ++a) {
            const int np = r.near[a], fp = np < 3 ? a + 3 : a;
            const F tn = (F::load_aligned(nd.box[np] + k) - F(np < 3 ? r.o_lo[a] : r.o_hi[a])) * F(r.inv[a]);
            const F tf = (F::load_aligned(nd.box[fp] + k) - F(fp < 3 ? r.o_lo[a] : r.o_hi[a])) * F(r.inv[a]);
            lo = xsimd::max(tn, lo);  // a NaN tn is dropped (max returns its second operand)
            hi = xsimd::min(tf, hi);
        }
        bits |= slab_verdict<Arch>(lo, hi, tmin_box, best_box, t_near, k);
    }
    return bits;
}

/// Starts loading what a walk visits next, when it pops an entry: a node's boxes, or a leaf's
/// first spheres (at 10^5–10^6 spheres most visits miss the caches; prefetching at the push
/// measured nothing, as the nearest child is popped at once).
template <class T>
[[gnu::always_inline]]
inline void prefetch_entry(const SphereView<T>& sp, const Bvh& bvh, std::uint32_t first, std::uint32_t count) noexcept {
    if (count == 0) return prefetch_node(bvh, first);
    for (const T* a : {sp.cx, sp.cy, sp.cz, sp.r2, sp.id}) __builtin_prefetch(a + first);
}

/// The nearest hit (or, `K.any_hit`, whether any) of the one ray broadcast in `r` over the BVH's
/// spheres. `best_t`/`best_id` start at (tmax, −1); t stays in r's (rescaled) units.
template <unsigned F, Walk K, class T, class Arch>
bool bvh_ray(const SphereView<T>& sp, const Bvh& bvh, const RayLanes<T, Arch>& r, const BoxRay& br, T tmin,
             T& best_t, std::int32_t& best_id) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    constexpr int W = S::W;
    struct Entry { std::uint32_t first, count; float t; };
    BvhStack<Entry> stack;
    stack.push({0, 0, -INFINITY});
    const float tmin_box = box_bound_below(tmin, br.to_box);
    float best_box = box_bound_above(best_t, br.to_box);
    while (!stack.empty()) {
        const Entry e = stack.pop();
        if (!stack.empty()) prefetch_entry(sp, bvh, stack.top().first, stack.top().count);
        if (e.t > best_box) continue;
        if (e.count > 0) {
            if constexpr (K.count) ++visit_counts.leaves, ++visit_counts.ray_leaves;
            for (std::uint32_t i = e.first; i < e.first + e.count; i += W) {
                typename S::M ok;
                const Batch3<T, Arch> centre{B::load_unaligned(sp.cx + i), B::load_unaligned(sp.cy + i),
                                             B::load_unaligned(sp.cz + i)};
                const B t = sphere_solve<F, K>(r, centre, B::load_unaligned(sp.r2 + i), ok);
                if (xsimd::none(ok)) continue;
                if constexpr (K.any_hit) {
                    if (xsimd::any(ok & (t < B(best_t)))) return true;
                } else {
                    ok = ok & (t <= B(best_t));  // only nearer roots or ties can change the answer
                    if (xsimd::none(ok)) continue;
                    alignas(64) T ts[W];
                    alignas(64) std::int32_t ids[W];
                    xsimd::select(ok, t, S::inf()).store_aligned(ts);
                    store_ids(B::load_unaligned(sp.id + i), ids);
                    for (const int l : set_bits(S::bits(ok))) {  // candidate lanes only
                        if (ts[l] < best_t || (ts[l] == best_t && ids[l] < best_id)) best_t = ts[l], best_id = ids[l];
                    }
                    best_box = box_bound_above(best_t, br.to_box);
                }
            }
            continue;
        }
        const BvhNode& nd = bvh.nodes[e.first];
        if constexpr (K.count) ++visit_counts.nodes, ++visit_counts.ray_nodes;
        alignas(64) float tn[kBvhWidth];
        unsigned bits = 0;
        if (br.all) {
            for (float& v : tn) v = -INFINITY;
            bits = occupied_children(nd);
        } else {
            bits = node_hits<Arch>(nd, br, tmin_box, best_box, tn);  // never an empty slot (occupied_children)
        }
        const int base = stack.mark();
        if constexpr (K.any_hit) {
            // Any hit ends the walk, so the order is free: unsorted pushes made the `occluded/`
            // streams of shadow rays 14 / 22 / 40 % faster at 10^4 / 10^5 / 10^6 spheres.
            for (const int c : set_bits(bits)) stack.push({nd.first[c], nd.count[c], tn[c]});
        } else {
            for (const int c : set_bits(bits)) stack.push_by_distance(base, {nd.first[c], nd.count[c], tn[c]});
        }
    }
    return false;
}

/// Lane 0 of a vector (the single-ray queries broadcast one ray to every lane).
template <class T, class Arch>
inline T lane0(Batch<T, Arch> v) noexcept {
    alignas(64) T a[Simd<T, Arch>::W];
    v.store_aligned(a);
    return a[0];
}

/// One ray's query over a BVH scene: spheres through the tree, then the planes. Nearest: t
/// (caller's units, +inf on a miss) and id; `K.any_hit`: returns whether the ray is occluded.
template <class T, class Arch, unsigned F, Walk K>
bool bvh_query(const SceneView<T>& s, const T o[3], const T d[3], T tmin, T tmax, T& t_out,
               std::int32_t& id_out) noexcept {
    using S = Simd<T, Arch>;
    using B = typename S::B;
    t_out = std::numeric_limits<T>::infinity(), id_out = -1;
    const RayLanes<T, Arch> r =
        make_lanes({B(o[0]), B(o[1]), B(o[2])}, {B(d[0]), B(d[1]), B(d[2])}, S::lanes(~0u, 0), B(tmin), B(tmax));
    if (xsimd::none(r.valid)) return false;
    const Bvh& bvh = *s.bvh;
    const T lo = lane0(r.eps), hi = lane0(r.tmax);
    T best = hi;
    std::int32_t id = -1;
    if ((F & kSpheres) != 0 && !bvh.nodes.empty()) {
        const T dr[3] = {lane0(r.d.x), lane0(r.d.y), lane0(r.d.z)};
        const BoxRay br = query_box_ray<T, F>(bvh, o, dr);
        if (bvh_ray<F, K>(s.spheres, bvh, r, br, lo, best, id)) return true;
    }
    if constexpr ((F & kPlanes) != 0) {
        Gather<T, Arch, K.any_hit> g{B(best), B(encode_id<T>(id)), S::none()};
        if constexpr (K.any_hit) g.t = r.tmax;
        planes_nearest<Walk{.any_hit = K.any_hit}>(s.planes, r, g);
        if constexpr (K.any_hit) return xsimd::any(g.hit);
        alignas(64) std::int32_t ids[S::W];
        store_ids(g.id, ids);
        best = lane0(g.t), id = ids[0];
    }
    if constexpr (!K.any_hit) {
        if (best < hi) t_out = r.scaled ? best * lane0(r.t_scale) : best, id_out = id;
    }
    return false;
}

}  // namespace
}  // namespace lanecast::detail
