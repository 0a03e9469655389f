#include <scenefile/rays_csv.hpp>

#include <cstdio>

namespace lanecast::scenefile {
namespace {

template <class T>
std::string format_hit_span(std::span<const Hit<T>> hits) {
    std::string out;
    out.reserve(hits.size() * 24);
    for (const auto& h : hits) append_hit_line(out, h.id, static_cast<double>(h.t));
    return out;
}

}  // namespace

void append_hit_line(std::string& out, std::int32_t id, double t) {
    if (id < 0) {
        out += "-1,inf\n";
        return;
    }
    char line[48];
    const int n = std::snprintf(line, sizeof line, "%d,%.17g\n", static_cast<int>(id), t);
    out.append(line, static_cast<std::size_t>(n));
}

std::string format_hits(std::span<const Hit<float>> hits) { return format_hit_span(hits); }
std::string format_hits(std::span<const Hit<double>> hits) { return format_hit_span(hits); }

std::string format_hits(std::span<const std::int32_t> ids, std::span<const double> t) {
    std::string out;
    out.reserve(ids.size() * 24);
    for (std::size_t i = 0; i < ids.size() && i < t.size(); ++i) append_hit_line(out, ids[i], t[i]);
    return out;
}

}  // namespace lanecast::scenefile
