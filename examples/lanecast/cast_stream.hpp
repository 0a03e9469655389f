#pragma once
/// \file cast_stream.hpp
/// What both ray formats share once a chunk holds rows: the cast, the answers in the output's
/// format, and the pipeline that writes them in order. Answers: CSV `id,t` lines (`1`/`0` for
/// occlusion), or an npy 1-d array of (id '<i4', t '<f4'|'<f8') records ('|u1' 1/0 for
/// occlusion) whose header is written first and, when the row count was not known then (CSV
/// rays), rewritten in place at the end with the same length.
#include "cast_job.hpp"
#include "ordered_pipeline.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace lanecast::cli {

/// One chunk of rays and its answers; the formats' chunks derive from it.
template <class T>
struct CastChunk {
    std::vector<T> rows;     ///< `count` rays of `columns` (6 or 8) values
    std::size_t count = 0;
    std::size_t columns = 0;
    double consumed = 0;     ///< the input read up to the end of this chunk, in Progress units
    std::optional<std::string> error;
    std::vector<T> t;
    std::vector<std::int32_t> id;
    std::vector<std::uint8_t> occluded;
    std::string out;         ///< the answers, encoded
};

/// Casts c.rows and encodes the answers in job.output into c.out; a kernel error goes to c.error
/// ("ORIGIN: cast: REASON").
template <class T>
void cast_chunk(const CastJob& job, CastChunk<T>& c);

/// The npy dtype of the answers ("'|u1'" or the hit records).
template <class T>
[[nodiscard]] std::string answers_descr(const CastJob& job);

/// Runs the pipeline of `Chunk` (a CastChunk<T>): `read` and `process` as run_ordered's; the
/// answers are written in order, each chunk counted by job.progress. `rows`: how many rays the
/// input declares (npy), or nothing (CSV: an npy header is then rewritten once they are counted,
/// so the output must be rewritable, checked before anything is read).
template <class Chunk, class T, class Read, class Process>
std::optional<std::string> stream_answers(const CastJob& job, std::optional<std::size_t> rows, Read read,
                                          Process process) {
    const bool npy = job.output == Format::npy;
    const std::string descr = npy ? answers_descr<T>(job) : "";
    const std::size_t reserve = npy && !rows ? scenefile::npy_header_reserve(descr) : 0;
    const auto header_at = job.out.rewritable_offset();
    if (npy && !rows && !header_at)
        return job.out.name() + ": npy answers to CSV rays need a file (their header, which counts them, is written last)";
    if (npy) {
        const std::string head = scenefile::npy_header(descr, rows.value_or(0), reserve);
        if (auto err = job.out.write(head.data(), head.size())) return err;
    }
    std::size_t written = 0;
    auto write = [&](Chunk& c) -> std::optional<std::string> {
        if (c.error) return c.error;
        if (auto err = job.out.write(c.out.data(), c.out.size())) return err;
        written += c.count;
        job.progress.advance(c.count, c.consumed);
        return std::nullopt;
    };
    auto err = run_ordered<Chunk>(job.workers, read, process, write);
    if (!err && npy && !rows) {
        const std::string head = scenefile::npy_header(descr, written, reserve);
        err = job.out.rewrite(*header_at, head.data(), head.size());
    }
    if (err) job.progress.end_line();
    else job.progress.finish();
    return err;
}

}  // namespace lanecast::cli
