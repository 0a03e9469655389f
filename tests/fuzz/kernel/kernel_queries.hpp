#pragma once
/// \file kernel_queries.hpp
/// Every query form of lanecast::Scene asked about a fuzz case's rays, recorded answer by
/// answer with what was asked, so that two scenes can be compared bit for bit and each answer
/// checked against the reference.
#include "kernel_case.hpp"

#include <cstdint>
#include <vector>

namespace lanecast_fuzz {

/// What an Answer holds.
enum class AnswerKind { nearest, occlusion, geometry };

/// One lane's (or one stream entry's) answer to one query.
struct Answer {
    const char* query;            ///< e.g. "packet", "coherent", "stream+interval", "occluded/raystream"
    AnswerKind kind;
    std::size_t ray;              ///< index into the case's rays
    lanecast::Ray<double> asked;  ///< the ray the kernel saw, widened from T (coherent: the shared direction)
    double lo, hi;                ///< the interval the kernel applied (epsilon or tmin in T, widened)
    bool active;                  ///< false: an inactive packet lane
    int status;                   ///< the call's lanecast::Status
    std::int32_t id;              ///< nearest: the id; occlusion: 0 or 1; geometry: the field (0..5)
    std::uint64_t t_bits;         ///< the bits of t (nearest) or of the geometry field, in T
    double t;                     ///< t (or the field) widened to double
    std::ptrdiff_t pair = -1;     ///< occlusion: the nearest answer for the same ray and interval
};

/// Asks `scene` about `c`'s rays in precision T: RayPacket (masks, geometry), CoherentPacket
/// (the first lane's direction, and (0, 0, −1)), packets with intervals, spans with and
/// without intervals, RayStream/HitStream with row stride 6, and occlusion for each form.
template <class T>
[[nodiscard]] std::vector<Answer> ask_all(const lanecast::Scene& scene, const KernelCase& c);

}  // namespace lanecast_fuzz
