#pragma once
/// \file cast_job.hpp
/// A `cast` run once its inputs are open: the rays are read in chunks, cast by worker threads
/// and their answers written in input order, each side in its own format (docs/design.md §11,
/// §15).
#include "cast_kernel.hpp"
#include "formats.hpp"
#include "ordered_pipeline.hpp"
#include "progress.hpp"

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
    Format output;               ///< the answers' format
    Progress& progress;          ///< told of each chunk written
};

/// CSV rays: lines of 6 or 8 numbers; the first ray line fixes the column count for the whole
/// input. Answers in `precision`. Returns the first error in input order.
[[nodiscard]] std::optional<std::string> cast_csv(const CastJob& job, Precision precision);

/// .npy rays (header already read into `rays`); answers in the rays' own precision.
[[nodiscard]] std::optional<std::string> cast_npy(const CastJob& job, const scenefile::NpyRays& rays);

}  // namespace lanecast::cli
