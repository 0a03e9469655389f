#include <scenefile/rays_csv.hpp>
#include <scenefile/text_file.hpp>

#include "float_cast.hpp"

#include <charconv>
#include <optional>
#include <system_error>

namespace lanecast::scenefile {
namespace {

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

/// The whole of `field` as a double, or an error ("not a number: ..."/"out of range: ...").
/// std::from_chars is locale-independent and accepts nan/inf but no leading '+'.
std::optional<std::string> parse_number(std::string_view field, double& out) {
    std::string_view digits = field;
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
    const char* end = digits.data() + digits.size();
    const auto [ptr, ec] = std::from_chars(digits.data(), end, out);
    if (ec == std::errc::result_out_of_range) return "out of range: \"" + std::string(field) + "\"";
    if (ec != std::errc() || ptr != end) return "not a number: \"" + std::string(field) + "\"";
    return std::nullopt;
}

/// One ray line; an error is "field 3: not a number: ..." or "expected 6 ..., got 5".
std::optional<std::string> parse_ray(std::string_view line, Ray<double>& ray) {
    double* fields[6] = {&ray.ox, &ray.oy, &ray.oz, &ray.dx, &ray.dy, &ray.dz};
    std::size_t count = 1;
    for (char c : line) count += c == ',' ? 1 : 0;
    if (count != 6)
        return "expected 6 comma-separated numbers, got " + std::to_string(count);
    for (int i = 0; i < 6; ++i) {
        const auto comma = line.find(',');
        if (auto err = parse_number(trim(line.substr(0, comma)), *fields[i]))
            return "field " + std::to_string(i + 1) + ": " + *err;
        line.remove_prefix(comma == std::string_view::npos ? line.size() : comma + 1);
    }
    return std::nullopt;
}

}  // namespace

Expected<std::vector<Ray<double>>> parse_rays_csv(std::string_view text, const std::string& origin) {
    std::vector<Ray<double>> rays;
    std::size_t line_number = 0;
    while (!text.empty()) {
        const auto newline = text.find('\n');
        const std::string_view line = trim(text.substr(0, newline));
        text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
        ++line_number;
        if (line.empty() || line.front() == '#') continue;
        Ray<double> ray{};
        if (auto err = parse_ray(line, ray))
            return Expected<std::vector<Ray<double>>>::failure(
                origin + ": line " + std::to_string(line_number) + ": " + *err);
        rays.push_back(ray);
    }
    return rays;
}

Expected<std::vector<Ray<double>>> load_rays_csv(const std::string& path) {
    const auto text = read_text_file(path);
    if (!text) return Expected<std::vector<Ray<double>>>::failure(text.error());
    return parse_rays_csv(*text, path);
}

std::vector<Ray<float>> to_float(std::span<const Ray<double>> rays) {
    std::vector<Ray<float>> out;
    out.reserve(rays.size());
    for (const auto& r : rays)
        out.push_back({detail::to_float(r.ox), detail::to_float(r.oy), detail::to_float(r.oz),
                       detail::to_float(r.dx), detail::to_float(r.dy), detail::to_float(r.dz)});
    return out;
}

}  // namespace lanecast::scenefile
