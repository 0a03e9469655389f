#pragma once
/// \file packet.hpp
/// Rays and hits in structure-of-arrays packets of 8 lanes, and single rays for streams.
#include <cstddef>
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

/// A ray's interval (docs/design.md §14): a root is accepted only if tmin < t < tmax.
/// Without an interval a ray has tmin = the scene's epsilon and tmax = +inf. A NaN bound or
/// tmin >= tmax makes the ray a miss (and never occluded).
template <class T>
struct Interval {
    T tmin = 0;
    T tmax = std::numeric_limits<T>::infinity();
};

/// The intervals of a packet's 8 rays, SoA like the packet.
template <class T>
struct alignas(64) IntervalPacket {
    T tmin[8], tmax[8];
};

/// Any number of rays read in place from the host's arrays (no copy): ray i has origin
/// origin[i·stride + 0..2] and direction direction[i·stride + 0..2]. Two (R, 3) arrays have
/// stride 3; rows `ox,oy,oz,dx,dy,dz[,tmin,tmax]` have stride 6 (or 8) with direction =
/// origin + 3. `tmin`/`tmax`, when not null, give ray i's interval at tmin[i·interval_stride]
/// (a null tmin means the scene's epsilon, a null tmax +inf).
template <class T>
struct RayStream {
    const T* origin = nullptr;
    const T* direction = nullptr;
    std::size_t count = 0;
    std::size_t stride = 3;
    const T* tmin = nullptr;
    const T* tmax = nullptr;
    std::size_t interval_stride = 1;
};

/// Where a stream's nearest hits go: ray i's t at t[i·t_stride], id at id[i·id_stride]
/// (-1 and +inf on a miss). Either pointer may be null when that output is not wanted.
template <class T>
struct HitStream {
    T* t = nullptr;
    std::int32_t* id = nullptr;
    std::size_t t_stride = 1;
    std::size_t id_stride = 1;
};

}  // namespace lanecast
