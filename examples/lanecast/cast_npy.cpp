// `cast --format npy`: fixed-size blocks of rows read straight into the kernel's input
// buffer, answers packed into records.
#include "cast_job.hpp"
#include "ordered_pipeline.hpp"

#include <cstring>
#include <new>
#include <vector>

namespace lanecast::cli {
namespace {

/// Rays per chunk: 64 Ki rows are 3–4 MiB of doubles, large enough to amortize the locks.
constexpr std::size_t kChunkRays = std::size_t(1) << 16;

template <class T>
struct NpyChunk {
    std::vector<T> rows;
    std::size_t count = 0;
    std::optional<std::string> error;
    std::vector<T> t;
    std::vector<std::int32_t> id;
    std::vector<std::uint8_t> out;  ///< the records, or the 1/0 bytes
};

template <class T>
void process(const CastJob& job, std::size_t columns, NpyChunk<T>& c) {
    if (c.error) return;
    const std::size_t n = c.count;
    c.t.resize(n), c.id.resize(n);
    const bool occlusion = job.query == Query::occluded;
    c.out.resize(occlusion ? n : n * (4 + sizeof(T)));
    const ChunkResults<T> results{c.t.data(), c.id.data(), c.out.data()};
    if (std::string err = cast_rows<T>(job.scene, job.query, c.rows.data(), n, columns, results); !err.empty()) {
        c.error = job.origin + ": cast: " + err;
        return;
    }
    if (occlusion) return;
    std::uint8_t* p = c.out.data();
    for (std::size_t i = 0; i < n; ++i, p += 4 + sizeof(T)) {
        std::memcpy(p, &c.id[i], 4);  // records are packed: t is not aligned
        std::memcpy(p + 4, &c.t[i], sizeof(T));
    }
}

template <class T>
std::optional<std::string> run(const CastJob& job, const scenefile::NpyRays& header) {
    const char* descr = job.query == Query::occluded ? "'|u1'"
                        : sizeof(T) == 4            ? "[('id', '<i4'), ('t', '<f4')]"
                                                    : "[('id', '<i4'), ('t', '<f8')]";
    const std::string head = scenefile::npy_header(descr, header.rows);
    if (auto err = job.out.write(head.data(), head.size())) return err;
    std::size_t remaining = header.rows, done = 0;
    bool finished = false;
    auto read = [&](NpyChunk<T>& c) {
        c.error.reset();
        if (finished) return false;
        if (remaining == 0) {  // a well-formed file ends exactly after its rows
            finished = true;
            if (std::fgetc(job.in) == EOF) return false;
            c.error = job.origin + ": more data after the " + std::to_string(header.rows) + " rays the npy header declares";
            return true;
        }
        c.count = std::min(remaining, kChunkRays);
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
        if (got != c.count) {
            finished = true;
            c.error = job.origin + ": truncated: the npy header declares " + std::to_string(header.rows) +
                      " rays, the data holds " + std::to_string(done);
        }
        return true;
    };
    auto write = [&](NpyChunk<T>& c) -> std::optional<std::string> {
        if (c.error) return c.error;
        return job.out.write(c.out.data(), c.out.size());
    };
    auto cast = [&](NpyChunk<T>& c) {
        try {
            process(job, header.columns, c);
        } catch (const std::bad_alloc&) {
            c.error = job.origin + ": out of memory casting a block of " + std::to_string(c.count) + " rays";
        }
    };
    return run_ordered<NpyChunk<T>>(job.workers, read, cast, write);
}

}  // namespace

std::optional<std::string> cast_npy(const CastJob& job, const scenefile::NpyRays& rays) {
    return rays.item_size == 4 ? run<float>(job, rays) : run<double>(job, rays);
}

}  // namespace lanecast::cli
