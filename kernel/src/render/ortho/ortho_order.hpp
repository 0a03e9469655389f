#pragma once
// A scene's spheres in the order an orthographic view meets them (docs/design.md §10). Every
// orthographic ray runs along −z, so the order of the spheres' nearest points, cz + r
// descending, is the same for every view: the sphere arrays are sorted into it once per scene
// and precision, on the first binned render, instead of once per render, and the binning then
// reads them in sequence. It only needs the order to be nearly front to back: it keeps its
// early-exit keys sorted by a suffix minimum (ortho_bins.cpp), so the rounding of cz + r never
// matters for the answers.
#include "common/aligned_vector.hpp"

#include <cstddef>
#include <atomic>
#include <mutex>

namespace lanecast::detail {

/// One precision's sphere arrays (as in SoaArrays), permuted front to back.
template <class T>
struct FrontToBack {
    AlignedVector<T> cx, cy, cz, r, r2, id;
};

/// Lazily built, then immutable: safe to read from any number of threads (built once, under a lock).
/// Costs 6 values per sphere in each precision rendered orthographically with binning.
class OrthoOrder {
public:
    /// The n spheres of these arrays by cz + r descending (in double), ties by index. The
    /// arrays must be the same on every call for one precision.
    template <class T>
    [[nodiscard]] const FrontToBack<T>& get(const T* cx, const T* cy, const T* cz, const T* r, const T* r2, const T* id,
                                            std::size_t n) const;

private:
    mutable std::mutex mutex_;
    mutable std::atomic<bool> ready_f32_{false}, ready_f64_{false};
    mutable FrontToBack<float> f32_;
    mutable FrontToBack<double> f64_;
};

}  // namespace lanecast::detail
