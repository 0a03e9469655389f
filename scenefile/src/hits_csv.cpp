#include <lanecast/scenefile/rays_csv.hpp>

#include <charconv>
#include <cstring>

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

char* append_hit(char* out, std::int32_t id, double t) noexcept {
    if (id < 0) {
        std::memcpy(out, "-1,inf\n", 7);
        return out + 7;
    }
    // Without a format argument, to_chars gives the shortest round-trip form ([charconv.to.chars]).
    out = std::to_chars(out, out + 11, id).ptr;
    *out++ = ',';
    out = std::to_chars(out, out + 26, t).ptr;
    *out++ = '\n';
    return out;
}

void append_hit_line(std::string& out, std::int32_t id, double t) {
    char line[kMaxHitLine];
    out.append(line, static_cast<std::size_t>(append_hit(line, id, t) - line));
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
