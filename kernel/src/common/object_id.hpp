#pragma once
// How object ids travel through the SIMD lanes (docs/design.md §12). An id rides in a T so that
// the nearest-hit reduction commits it with the same `select` as t, and exact ties compare ids
// with the same `<` as t. Double holds every int32 exactly. Float holds integers exactly only
// to 2^24, so a float lane carries the id's 32-bit integer pattern instead, offset by 2^23:
// the bits 0x00800000 + id are a positive *normal* float for every id up to kMaxFloatId, and
// positive floats order exactly as their bit patterns do. Keeping them normal matters: a host
// running with FTZ/DAZ (as Embree asks) would flush subnormals to zero and merge ids.
// "No object" is 0.0f (double: −1), below every id.
#include <cstdint>
#include <cstring>

namespace lanecast::detail {

inline constexpr std::uint32_t kFloatIdOffset = 0x00800000u;
/// The largest id a float lane can carry: the last finite positive float's bits minus the offset.
inline constexpr std::int64_t kMaxFloatId = 0x7F7FFFFFll - std::int64_t(kFloatIdOffset);

/// The lane value of object `id` (id >= -1; -1 = no object).
template <class T>
inline T encode_id(std::int64_t id) noexcept {
    if constexpr (sizeof(T) == sizeof(float)) {
        if (id < 0) return 0.0f;
        const std::uint32_t bits = std::uint32_t(id) + kFloatIdOffset;
        float v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    } else {
        return T(id);
    }
}

/// The id a lane value stands for (-1 for "no object").
template <class T>
inline std::int32_t decode_id(T v) noexcept {
    if constexpr (sizeof(T) == sizeof(float)) {
        std::uint32_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        return bits < kFloatIdOffset ? -1 : std::int32_t(bits - kFloatIdOffset);
    } else {
        return std::int32_t(v);
    }
}

}  // namespace lanecast::detail
