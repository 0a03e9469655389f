#pragma once
// Shared SIMD vocabulary of the kernels: the batch types named once per (T, Arch), lane masks,
// root acceptance and the NaN-safe commit of a candidate hit. Included only by isa_*.cpp;
// everything here is a template on Arch, so each ISA's instantiation is a distinct symbol.
#include "common/object_id.hpp"

#include <xsimd/xsimd.hpp>

#include <immintrin.h>

#include <cstdint>
#include <limits>
#include <type_traits>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// One vector of rays' values and one mask of rays, as parameter types: alias templates are
/// deduced through (`Simd<T, Arch>::B` is not), so calls need not spell `<T, Arch>`.
template <class T, class Arch>
using Batch = xsimd::batch<T, Arch>;
template <class T, class Arch>
using Mask = xsimd::batch_bool<T, Arch>;

template <class T, class Arch>
struct Simd {
    using B = Batch<T, Arch>;               ///< one vector of rays' values
    using M = Mask<T, Arch>;                ///< one mask of rays
    static constexpr int W = int(B::size);  ///< lanes per vector

    static B inf() noexcept { return B(std::numeric_limits<T>::infinity()); }
    /// A mask with no lane set.
    static M none() noexcept { return B(T(0)) != B(T(0)); }
    /// The lane value of "no object" (object_id.hpp): below every id.
    static B no_id() noexcept { return B(encode_id<T>(-1)); }

    /// Lane l of `m` as bit l (xsimd 8.1 has no mask(): one instruction per ISA here).
    static unsigned bits(M m) noexcept {
        constexpr bool f32 = sizeof(T) == sizeof(float);
        if constexpr (std::is_same_v<Arch, xsimd::avx512bw>) {
            return unsigned(typename M::register_type(m));
        } else if constexpr (std::is_same_v<Arch, xsimd::avx2>) {
            if constexpr (f32) return unsigned(_mm256_movemask_ps(m)); else return unsigned(_mm256_movemask_pd(m));
        } else if constexpr (std::is_same_v<Arch, xsimd::sse4_2>) {
            if constexpr (f32) return unsigned(_mm_movemask_ps(m)); else return unsigned(_mm_movemask_pd(m));
        } else {
            alignas(64) T v[W];
            xsimd::select(m, B(T(1)), B(T(0))).store_aligned(v);
            unsigned out = 0;
            for (int l = 0; l < W; ++l) out |= (v[l] != T(0) ? 1u : 0u) << l;
            return out;
        }
    }

    /// Lanes [0, W) of `mask` starting at bit `first` as a vector mask.
    static M lanes(unsigned mask, int first) noexcept {
        if constexpr (std::is_same_v<Arch, xsimd::avx512bw>)
            return M(typename M::register_type((mask >> first) & ((1u << W) - 1u)));
        if ((mask >> first & ((1u << W) - 1u)) == (1u << W) - 1u) return B(T(0)) == B(T(0));
        alignas(64) T bits[W];
        for (int l = 0; l < W; ++l) bits[l] = T(((mask >> (first + l)) & 1u) ? 1 : 0);
        return B::load_aligned(bits) != B(T(0));
    }

    /// A root is accepted iff epsilon < t < +inf (ordered compares: NaN is never accepted).
    static M accepted(B t, B eps) noexcept { return (t > eps) & (t < inf()); }

    /// The nearer root if accepted; the farther only if the nearer lies at or behind epsilon
    /// (an overflowed or NaN nearer root is not "behind": that lane misses rather than
    /// returning the exit root, docs/design.md §6). `ok` is narrowed to the lanes that hit.
    static B choose_root(B near, B far, B eps, M& ok) noexcept {
        const M near_ok = accepted(near, eps);
        const M far_ok = (near <= eps) & accepted(far, eps);
        ok = ok & (near_ok | far_ok);
        return xsimd::select(near_ok, near, far);
    }

    /// Commit candidates in `ok` that are nearer (ties: lower id). `TieBreak` is needed only
    /// when objects are not visited in id order. `t` must be ordered-valid on `ok` lanes.
    template <bool TieBreak>
    static void commit(M ok, B t, B id, B& best_t, B& best_id) noexcept {
        M better = t < best_t;
        if constexpr (TieBreak) better = better | ((t == best_t) & (id < best_id));
        better = better & ok;
        best_t = xsimd::select(better, t, best_t);
        best_id = xsimd::select(better, id, best_id);
    }
};

/// Decodes W lane ids (object_id.hpp) into `out` (aligned): −1 for "no object".
template <class T, class Arch>
inline void store_ids(Batch<T, Arch> id, std::int32_t* out) noexcept {
    if constexpr (sizeof(T) == sizeof(float)) {
        using I = xsimd::batch<std::int32_t, Arch>;
        const I bits = xsimd::bitwise_cast<I>(id) - I(std::int32_t(kFloatIdOffset));
        xsimd::max(bits, I(-1)).store_aligned(out);  // "no object" (bits 0) lands below −1
    } else {
        alignas(64) T v[Simd<T, Arch>::W];
        id.store_aligned(v);
        for (int l = 0; l < Simd<T, Arch>::W; ++l) out[l] = std::int32_t(v[l]);
    }
}

/// What a traversal gathers per lane. Nearest (`AnyHit` false): the committed t, which starts
/// at the lane's tmax so that only roots below it commit, and its id. Occlusion: whether some
/// root was accepted below tmax; `add` then says when every valid lane is occluded, so the
/// traversal may stop (docs/design.md §14).
template <class T, class Arch, bool AnyHit>
struct Gather {
    using S = Simd<T, Arch>;
    typename S::B t, id;
    typename S::M hit;

    static Gather start(typename S::B tmax) noexcept { return {tmax, S::no_id(), S::none()}; }

    /// Records candidates `ok` (roots `tc` of objects `idc`); true = the traversal may stop.
    template <bool TieBreak>
    bool add(typename S::M ok, typename S::B tc, typename S::B idc, typename S::M valid) noexcept {
        if constexpr (AnyHit) {
            hit = hit | (ok & (tc < t));
            return xsimd::all(hit | !valid);
        } else {
            S::template commit<TieBreak>(ok, tc, idc, t, id);
            return false;
        }
    }
};

}  // namespace
}  // namespace lanecast::detail
