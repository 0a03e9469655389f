#pragma once
// Three vectors that travel together — a ray's origin or direction, a sphere's centre, a
// plane's point or normal, an offset f = o − c — as one deducible parameter. The operations
// are the component-wise ones the solves wrote out by hand, in the same order: a·b is
// (ax·bx + ay·by) + az·bz, so grouping the components changes no rounding.
#include "common/simd_common.hpp"

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// W points or vectors, one vector per component.
template <class T, class Arch>
struct Batch3 {
    Batch<T, Arch> x, y, z;
};

/// Component-wise a − b.
template <class T, class Arch>
inline Batch3<T, Arch> operator-(const Batch3<T, Arch>& a, const Batch3<T, Arch>& b) noexcept {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}

/// Component-wise a + b.
template <class T, class Arch>
inline Batch3<T, Arch> operator+(const Batch3<T, Arch>& a, const Batch3<T, Arch>& b) noexcept {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}

/// Each component of v times s.
template <class T, class Arch>
inline Batch3<T, Arch> operator*(Batch<T, Arch> s, const Batch3<T, Arch>& v) noexcept {
    return {s * v.x, s * v.y, s * v.z};
}

/// a·b, summed x, then y, then z.
template <class T, class Arch>
inline Batch<T, Arch> dot(const Batch3<T, Arch>& a, const Batch3<T, Arch>& b) noexcept {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

}  // namespace
}  // namespace lanecast::detail
