// `cast --format csv`: chunks of whole lines, parsed, cast and formatted by the workers.
#include "cast_job.hpp"
#include "ordered_pipeline.hpp"

#include <lanecast/scenefile/line_reader.hpp>
#include <lanecast/scenefile/rays_csv.hpp>

#include <new>
#include <vector>

namespace lanecast::cli {
namespace {

template <class T>
struct CsvChunk {
    std::string text;
    std::size_t first_line = 1;
    std::size_t columns = 0;  ///< 0 = no ray line seen yet (then the chunk has none)
    bool free_columns = false;  ///< the first ray line has neither 6 nor 8 fields
    std::optional<std::string> error;
    std::vector<double> parsed;
    std::vector<T> rows;
    std::vector<T> t;
    std::vector<std::int32_t> id;
    std::vector<std::uint8_t> occluded;
    std::string out;
};

template <class T>
void process(const CastJob& job, CsvChunk<T>& c) {
    if (c.error) return;
    c.parsed.clear();
    c.out.clear();
    if (c.columns == 0) return;
    c.parsed.reserve(c.text.size() / 8);
    if (const auto err = scenefile::parse_ray_lines(c.text, c.columns, c.parsed)) {
        std::string message = err->message;
        if (message.starts_with("expected ") && c.free_columns) message.replace(0, 10, "expected 6 or 8");
        else if (message.starts_with("expected ")) message += " (as the first ray line)";
        c.error = job.origin + ": line " + std::to_string(c.first_line + err->line - 1) + ": " + message;
        return;
    }
    const std::size_t count = c.parsed.size() / c.columns;
    const T* rows = nullptr;
    if constexpr (std::is_same_v<T, float>) {
        c.rows.resize(c.parsed.size());
        scenefile::round_to_float(c.parsed, c.rows.data());
        rows = c.rows.data();
    } else {
        rows = c.parsed.data();
    }
    c.t.resize(count), c.id.resize(count), c.occluded.resize(count);
    if (std::string err = cast_rows<T>(job.scene, job.query, rows, count, c.columns,
                                       {c.t.data(), c.id.data(), c.occluded.data()});
        !err.empty()) {
        c.error = job.origin + ": cast: " + err;
        return;
    }
    c.out.resize(count * scenefile::kMaxHitLine);
    char* p = c.out.data();
    if (job.query == Query::occluded) {
        for (std::size_t i = 0; i < count; ++i) *p++ = c.occluded[i] ? '1' : '0', *p++ = '\n';
    } else {
        for (std::size_t i = 0; i < count; ++i) p = scenefile::append_hit(p, c.id[i], static_cast<double>(c.t[i]));
    }
    c.out.resize(static_cast<std::size_t>(p - c.out.data()));
}

template <class T>
std::optional<std::string> run(const CastJob& job) {
    scenefile::LineReader reader(job.in, job.origin);
    std::size_t columns = 0;
    std::optional<std::string> read_error;
    auto read = [&](CsvChunk<T>& c) {
        c.error.reset();
        if (!reader.next(c.text, c.first_line, c.error)) return false;
        if (columns == 0 && !c.error) columns = scenefile::first_ray_columns(c.text);
        // A first ray line that has neither 6 nor 8 fields fails in process() at its own line.
        c.free_columns = columns != 6 && columns != 8;
        c.columns = columns == 0 ? 0 : c.free_columns ? 6 : columns;
        return true;
    };
    auto write = [&](CsvChunk<T>& c) -> std::optional<std::string> {
        if (c.error) return c.error;
        return job.out.write(c.out.data(), c.out.size());
    };
    auto cast = [&](CsvChunk<T>& c) {
        try {
            process(job, c);
        } catch (const std::bad_alloc&) {
            c.error = job.origin + ": line " + std::to_string(c.first_line) + ": out of memory casting the rays from here";
        }
    };
    return run_ordered<CsvChunk<T>>(job.workers, read, cast, write);
}

}  // namespace

std::optional<std::string> cast_csv(const CastJob& job, Precision precision) {
    return precision == Precision::f32 ? run<float>(job) : run<double>(job);
}

}  // namespace lanecast::cli
