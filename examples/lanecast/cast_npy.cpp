// .npy rays: fixed-size blocks of rows read straight into the kernel's input buffer.
#include "cast_stream.hpp"

#include <new>

namespace lanecast::cli {
namespace {

/// Rays per chunk: 64 Ki rows are 3–4 MiB of doubles, large enough to amortize the locks.
constexpr std::size_t kChunkRays = std::size_t(1) << 16;

template <class T>
std::optional<std::string> run(const CastJob& job, const scenefile::NpyRays& header) {
    std::size_t remaining = header.rows, done = 0;
    bool finished = false;
    auto read = [&](CastChunk<T>& c) {
        c.error.reset();
        if (finished) return false;
        if (remaining == 0) {  // a well-formed file ends exactly after its rows
            finished = true;
            if (std::fgetc(job.in) == EOF) return false;
            c.error = job.origin + ": more data after the " + std::to_string(header.rows) + " rays the npy header declares";
            return true;
        }
        c.count = std::min(remaining, kChunkRays);
        c.columns = header.columns;
        try {
            c.rows.resize(c.count * header.columns);
        } catch (const std::bad_alloc&) {
            finished = true;
            c.error = job.origin + ": out of memory reading rays " + std::to_string(done) + ".." +
                      std::to_string(done + c.count - 1);
            return true;
        }
        const std::size_t got = std::fread(c.rows.data(), sizeof(T) * header.columns, c.count, job.in);
        done += got, remaining -= c.count;
        c.consumed = double(done);
        if (got != c.count) {
            finished = true;
            c.error = job.origin + ": truncated: the npy header declares " + std::to_string(header.rows) +
                      " rays, the data holds " + std::to_string(done);
        }
        return true;
    };
    auto process = [&](CastChunk<T>& c) {
        if (c.error) return;
        try {
            cast_chunk<T>(job, c);
        } catch (const std::bad_alloc&) {
            c.error = job.origin + ": out of memory casting a block of " + std::to_string(c.count) + " rays";
        }
    };
    return stream_answers<CastChunk<T>, T>(job, header.rows, read, process);
}

}  // namespace

std::optional<std::string> cast_npy(const CastJob& job, const scenefile::NpyRays& rays) {
    return rays.item_size == 4 ? run<float>(job, rays) : run<double>(job, rays);
}

}  // namespace lanecast::cli
