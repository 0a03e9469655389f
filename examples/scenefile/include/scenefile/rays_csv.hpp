#pragma once
/// \file rays_csv.hpp
/// Ray files in (`ox,oy,oz,dx,dy,dz` per line) and hit files out (`id,t` per line), DESIGN.md §11.
#include <lanecast/packet.hpp>
#include <lanecast/status.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scenefile {

/// Parses ray lines: exactly 6 comma-separated numbers (spaces around a field allowed;
/// decimal or exponent form, `nan`, `inf`, `-inf`, `+` sign accepted; the whole field must be
/// the number). Blank lines and lines whose first non-blank character is '#' are skipped.
/// Errors: "ORIGIN: line 7: expected 6 comma-separated numbers, got 5",
/// "ORIGIN: line 7: field 3: not a number: \"abc\"", "ORIGIN: line 7: field 3: out of range: ...".
[[nodiscard]] Expected<std::vector<Ray<double>>> parse_rays_csv(std::string_view text,
                                                                const std::string& origin);

/// Reads the file at `path` and parses it with origin = path.
[[nodiscard]] Expected<std::vector<Ray<double>>> load_rays_csv(const std::string& path);

/// Each ray rounded to float (round to nearest, as a float query sees it).
[[nodiscard]] std::vector<Ray<float>> to_float(std::span<const Ray<double>> rays);

/// Appends one hit line: "id,t\n" with t as %.17g (exact for float and double), or "-1,inf\n"
/// when id < 0.
void append_hit_line(std::string& out, std::int32_t id, double t);

/// One line per hit, in order (float t widened exactly).
[[nodiscard]] std::string format_hits(std::span<const Hit<float>> hits);
[[nodiscard]] std::string format_hits(std::span<const Hit<double>> hits);
/// One line per (ids[i], t[i]). Precondition: ids.size() == t.size().
[[nodiscard]] std::string format_hits(std::span<const std::int32_t> ids, std::span<const double> t);

}  // namespace lanecast::scenefile
