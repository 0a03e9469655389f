#pragma once
/// \file rays_csv.hpp
/// Ray files in (`ox,oy,oz,dx,dy,dz[,tmin,tmax]` per line) and hit files out (`id,t` per
/// line), docs/design.md §11 and §14.
#include <lanecast/packet.hpp>
#include <lanecast/status.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scenefile {

/// The longest line `append_hit` writes: "-2147483648," + a 24-character double + "\n".
inline constexpr std::size_t kMaxHitLine = 40;

/// A bad line found by parse_ray_lines: `line` counts from 1 at the start of the text given.
struct RayLineError {
    std::size_t line;
    std::string message;  ///< e.g. "field 3: not a number: \"abc\""
};

/// The number of comma-separated fields of the first ray line of `text` (blank lines and
/// lines whose first non-blank character is '#' are not ray lines), or 0 if there is none.
[[nodiscard]] std::size_t first_ray_columns(std::string_view text) noexcept;

/// Parses every ray line of `text` (lines end at '\n' or at the end of text), appending
/// `columns` doubles per ray to `rows`. Each field is a decimal or exponent number, `nan`,
/// `inf`, `-inf`, optionally with a '+' sign and spaces or tabs around it; the whole field
/// must be the number. Every ray line must have exactly `columns` fields. On error `rows`
/// holds the rays before the bad line. Messages: "expected 6 comma-separated numbers, got 5",
/// "field 3: not a number: \"abc\"", "field 3: out of range: \"1e400\"".
[[nodiscard]] std::optional<RayLineError> parse_ray_lines(std::string_view text, std::size_t columns,
                                                          std::vector<double>& rows);

/// Parses a whole 6-column ray file; errors are "ORIGIN: line 7: MESSAGE".
[[nodiscard]] Expected<std::vector<Ray<double>>> parse_rays_csv(std::string_view text,
                                                                const std::string& origin);

/// Reads the file at `path` ("-" = standard input) and parses it with parse_rays_csv.
[[nodiscard]] Expected<std::vector<Ray<double>>> load_rays_csv(const std::string& path);

/// Each ray rounded to float (round to nearest, as a float query sees it).
[[nodiscard]] std::vector<Ray<float>> to_float(std::span<const Ray<double>> rays);

/// out[i] = in[i] rounded to float (round to nearest; beyond float's range ±inf, never UB).
void round_to_float(std::span<const double> in, float* out) noexcept;

/// Writes one hit line at `out` (room for kMaxHitLine chars) and returns its end: "id,t\n",
/// or "-1,inf\n" when id < 0. t is the shortest decimal that std::strtod reads back to
/// exactly t (std::to_chars' round-trip guarantee), so it is as exact as the %.17g it
/// replaces; a float t is widened to double first, so reading it back as double or as
/// float gives that float exactly.
char* append_hit(char* out, std::int32_t id, double t) noexcept;

/// Appends one hit line to `out` (as append_hit).
void append_hit_line(std::string& out, std::int32_t id, double t);

/// One line per hit, in order (float t widened exactly).
[[nodiscard]] std::string format_hits(std::span<const Hit<float>> hits);
[[nodiscard]] std::string format_hits(std::span<const Hit<double>> hits);
/// One line per (ids[i], t[i]). Precondition: ids.size() == t.size().
[[nodiscard]] std::string format_hits(std::span<const std::int32_t> ids, std::span<const double> t);

}  // namespace lanecast::scenefile
