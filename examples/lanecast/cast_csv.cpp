// CSV rays: chunks of whole lines, parsed and cast by the workers.
#include "cast_stream.hpp"

#include <lanecast/scenefile/line_reader.hpp>
#include <lanecast/scenefile/rays_csv.hpp>

#include <new>
#include <vector>

namespace lanecast::cli {
namespace {

template <class T>
struct CsvChunk : CastChunk<T> {
    std::string text;
    std::size_t first_line = 1;
    bool free_columns = false;  ///< the first ray line has neither 6 nor 8 fields
    std::vector<double> parsed; ///< float rays before rounding (double ones parse into rows)
};

/// Where the parser puts a chunk's numbers: straight into the rows for double rays.
template <class T>
std::vector<double>& parsed_values(CsvChunk<T>& c) {
    if constexpr (std::is_same_v<T, double>) return c.rows;
    else return c.parsed;
}

template <class T>
void parse(const CastJob& job, CsvChunk<T>& c) {
    std::vector<double>& values = parsed_values(c);
    values.clear();
    c.count = 0;
    if (c.columns == 0) return;  // no ray line yet
    values.reserve(c.text.size() / 8);
    if (const auto err = scenefile::parse_ray_lines(c.text, c.columns, values)) {
        std::string message = err->message;
        if (message.starts_with("expected ") && c.free_columns) message.replace(0, 10, "expected 6 or 8");
        else if (message.starts_with("expected ")) message += " (as the first ray line)";
        c.error = job.origin + ": line " + std::to_string(c.first_line + err->line - 1) + ": " + message;
        return;
    }
    c.count = values.size() / c.columns;
    if constexpr (std::is_same_v<T, float>) {
        c.rows.resize(values.size());
        scenefile::round_to_float(values, c.rows.data());
    }
}

template <class T>
std::optional<std::string> run(const CastJob& job) {
    scenefile::LineReader reader(job.in, job.origin);
    std::size_t columns = 0;
    double consumed = 0;
    auto read = [&](CsvChunk<T>& c) {
        c.error.reset();
        if (!reader.next(c.text, c.first_line, c.error)) return false;
        consumed += double(c.text.size());
        c.consumed = consumed;
        if (columns == 0 && !c.error) columns = scenefile::first_ray_columns(c.text);
        // A first ray line that has neither 6 nor 8 fields fails in parse() at its own line.
        c.free_columns = columns != 6 && columns != 8;
        c.columns = columns == 0 ? 0 : c.free_columns ? 6 : columns;
        return true;
    };
    auto process = [&](CsvChunk<T>& c) {
        if (c.error) return;
        try {
            parse(job, c);
            c.out.clear();
            if (!c.error && c.count > 0) cast_chunk<T>(job, c);
        } catch (const std::bad_alloc&) {
            c.error = job.origin + ": line " + std::to_string(c.first_line) + ": out of memory casting the rays from here";
        }
    };
    return stream_answers<CsvChunk<T>, T>(job, std::nullopt, read, process);
}

}  // namespace

std::optional<std::string> cast_csv(const CastJob& job, Precision precision) {
    return precision == Precision::f32 ? run<float>(job) : run<double>(job);
}

}  // namespace lanecast::cli
