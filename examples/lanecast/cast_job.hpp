#pragma once
/// \file cast_job.hpp
/// A `cast` run once its inputs are open: the formats stream rays through the kernel in
/// chunks over worker threads, answers written in input order (docs/design.md §11, §15).
#include "cast_kernel.hpp"
#include "ordered_pipeline.hpp"

#include <lanecast/render.hpp>
#include <lanecast/scene.hpp>
#include <lanecast/scenefile/npy.hpp>
#include <lanecast/scenefile/output.hpp>

#include <cstdio>
#include <optional>
#include <string>

namespace lanecast::cli {

/// What every format needs.
struct CastJob {
    const Scene& scene;
    Query query;
    Workers workers;             ///< how many threads cast, and whether fewer will do
    std::FILE* in;               ///< the rays, positioned at their first byte
    std::string origin;          ///< the rays' name in messages (path or "<stdin>")
    scenefile::Output& out;      ///< answers go here (committed by the caller on success)
};

/// CSV in, CSV out: `id,t` or `1`/`0` per ray line. The first ray line fixes the column
/// count (6 or 8) for the whole input. Returns the first error in input order.
[[nodiscard]] std::optional<std::string> cast_csv(const CastJob& job, Precision precision);

/// .npy in (header already read into `rays`), .npy out: a structured array of (id <i4,
/// t <f4|<f8) records, or a '|u1' array of 1/0 for occlusion; precision = the rays' dtype.
[[nodiscard]] std::optional<std::string> cast_npy(const CastJob& job, const scenefile::NpyRays& rays);

}  // namespace lanecast::cli
