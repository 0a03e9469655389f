#pragma once
// Shared SIMD vocabulary of the kernels: the batch types named once per (T, Arch), lane masks,
// root acceptance and the NaN-safe commit of a candidate hit. Included only by isa_*.cpp;
// everything here is a template on Arch, so each ISA's instantiation is a distinct symbol.
#include <xsimd/xsimd.hpp>

#include <cstdint>
#include <limits>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

template <class T, class Arch>
struct Simd {
    using B = xsimd::batch<T, Arch>;        ///< one vector of rays' values
    using M = xsimd::batch_bool<T, Arch>;   ///< one mask of rays
    static constexpr int W = int(B::size);  ///< lanes per vector

    static B inf() noexcept { return B(std::numeric_limits<T>::infinity()); }

    /// Lanes [0, W) of `mask` starting at bit `first` as a vector mask.
    static M lanes(unsigned mask, int first) noexcept {
        alignas(64) T bits[W];
        for (int l = 0; l < W; ++l) bits[l] = T(((mask >> (first + l)) & 1u) ? 1 : 0);
        return B::load_aligned(bits) != B(T(0));
    }

    /// A root is accepted iff epsilon < t < +inf (ordered compares: NaN is never accepted).
    static M accepted(B t, B eps) noexcept { return (t > eps) & (t < inf()); }

    /// The nearer root if accepted; the farther only if the nearer lies at or behind epsilon
    /// (an overflowed or NaN nearer root is not "behind": that lane misses rather than
    /// returning the exit root, DESIGN.md §6). `ok` is narrowed to the lanes that hit.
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

}  // namespace
}  // namespace lanecast::detail
