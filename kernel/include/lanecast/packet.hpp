#pragma once
/// \file packet.hpp
/// Rays and hits in structure-of-arrays packets of 8 lanes, and single rays for streams.
#include <cstdint>
#include <limits>

namespace lanecast {

/// The packet width of the API. Kernels may process two packets per instruction internally.
inline constexpr int kPacketSize = 8;

/// Bit i set = lane i is active. Inactive lanes are never read and their results are a miss.
using LaneMask = std::uint8_t;
inline constexpr LaneMask kAllLanes = 0xFF;

/// The mask of the first `count` lanes (count clamped to 0..8).
[[nodiscard]] constexpr LaneMask lanes_first(int count) noexcept {
    return count <= 0 ? LaneMask{0} : count >= 8 ? kAllLanes : LaneMask((1u << count) - 1u);
}

/// 8 rays p = o + t d, SoA. Directions need not be unit length.
template <class T>
struct alignas(64) RayPacket {
    T ox[8], oy[8], oz[8];
    T dx[8], dy[8], dz[8];
};

/// 8 rays sharing one direction (e.g. an orthographic view): per-object terms are hoisted.
template <class T>
struct alignas(64) CoherentPacket {
    T ox[8], oy[8], oz[8];
    T dx = 0, dy = 0, dz = -1;
};

/// Nearest hit per lane: `id` is the object's insertion index, -1 with t = +inf on a miss.
template <class T>
struct alignas(64) HitPacket {
    T t[8];
    std::int32_t id[8];
};

/// Hit point and unit outward normal of the winning object, filled only when asked for.
/// Lanes that miss are set to NaN.
template <class T>
struct alignas(64) HitGeometry {
    T px[8], py[8], pz[8];
    T nx[8], ny[8], nz[8];
};

/// One ray, for the stream entry point.
template <class T>
struct Ray {
    T ox, oy, oz, dx, dy, dz;
};

/// One hit, for the stream entry point (-1 and +inf on a miss).
template <class T>
struct Hit {
    T t = std::numeric_limits<T>::infinity();
    std::int32_t id = -1;
};

}  // namespace lanecast
