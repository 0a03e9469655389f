#pragma once
// The float rays' box pad (bvh_traverse.hpp, query_box_ray): the double bound's pad and origin
// shift computed in float arithmetic, rounded so that they are never smaller. Plain templates
// over the value type, float or an xsimd float vector, so that one ray and a vector of them
// get the same bits.
#include "bvh/bvh.hpp"
#include "common/rounding.hpp"
#include "common/variant.hpp"

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

/// Sets Bvh::extent_f and Bvh::textbook_f from `extent` and `min_radius`.
inline void set_float_pad_terms(Bvh& bvh) noexcept {
    bvh.extent_f = float_above(bvh.extent);
    bvh.textbook_f = float_above(64 * 0x1p-24 * (1 + 0x1p-18) / bvh.min_radius);
}

/// The pad of query_box_ray for float rays, in float arithmetic (V: float, or a vector of
/// floats): reach·72u [+ reach·(reach·64u/r_min)], from Bvh::extent_f and Bvh::textbook_f, which
/// are rounded up. Every term is non-negative, so its roundings compose: reach's 3, and on the
/// textbook term reach's twice more, two products and the sum, under 10u relative in all; the
/// factor 1 + 2^−18 = 1 + 64u on each constant makes the float pad at least the real pad of
/// query_box_ray's bound.
template <unsigned F, class V>
inline V float_box_pad(const Bvh& bvh, V ax, V ay, V az) noexcept {
    constexpr float c = float(72 * 0x1p-24 * (1 + 0x1p-18));  // exact: 72·2^−24 + 72·2^−42 fits 24 bits
    const V reach = ((ax + ay) + az) + V(bvh.extent_f);
    V pad = reach * V(c);
    if constexpr ((F & kTextbook) != 0) pad = pad + reach * (reach * V(bvh.textbook_f));
    return pad;
}

/// Origin coordinate `o` shifted by the float pad `pad` (float or a float vector): `o ± grown`,
/// grown = pad + 2^−21(|o| + pad). Rounding pad + …, and then o ± grown, to nearest loses at most
/// about 2u(|o| + pad), below the 8u·(|o| + pad) added, so the shifted origin still lies at least
/// `pad` beyond o.
template <class V>
inline V float_grown(V abs_o, V pad) noexcept {
    return pad + V(0x1p-21f) * (abs_o + pad);
}

}  // namespace
}  // namespace lanecast::detail
