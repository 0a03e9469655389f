// The ray-line parser: one pass with std::from_chars (locale-free, exact, fast); the slow
// path that names the bad field runs only once a line has failed.
#include <lanecast/scenefile/rays_csv.hpp>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <system_error>

namespace lanecast::scenefile {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

/// Parses `field` (already trimmed) as a whole double. from_chars takes no leading '+'.
std::errc parse_field(std::string_view field, double& out) {
    if (field.size() > 1 && field[0] == '+' && field[1] != '-') field.remove_prefix(1);
    const char* end = field.data() + field.size();
    const auto [ptr, ec] = std::from_chars(field.data(), end, out);
    if (ec != std::errc()) return ec;
    return ptr == end ? std::errc() : std::errc::invalid_argument;
}

/// 10^0 … 10^22: exact doubles (5^22 < 2^53), the largest exact power of ten.
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// The common plain decimal ("-73.38406"): at most 19 digits, no exponent, mantissa m <= 2^53
/// and at most 22 fraction digits. Then m and 10^k are exact doubles and m / 10^k is one
/// correctly rounded division: the same double as std::from_chars (Clinger's fast path,
/// "How to read floating point numbers accurately", PLDI 1990). Anything else returns null
/// and is left to from_chars.
const char* parse_plain_decimal(const char* p, const char* end, double& out) {
    const bool negative = p < end && *p == '-';
    p += negative ? 1 : 0;
    std::uint64_t m = 0;
    int digits = 0, fraction = 0;
    for (; p < end && *p >= '0' && *p <= '9'; ++p, ++digits) m = m * 10 + std::uint64_t(*p - '0');
    if (p < end && *p == '.') {
        for (++p; p < end && *p >= '0' && *p <= '9'; ++p, ++digits, ++fraction) m = m * 10 + std::uint64_t(*p - '0');
    }
    if (digits == 0 || digits > 19 || fraction > 22 || m > (std::uint64_t(1) << 53)) return nullptr;
    if (p < end && (*p == 'e' || *p == 'E' || *p == 'x' || *p == 'X')) return nullptr;
    const double v = static_cast<double>(m) / kPow10[fraction];
    out = negative ? -v : v;
    return p;
}

/// Fast path: `columns` fields into `out`; false at the first problem of any kind.
bool parse_line_fast(const char* p, const char* end, std::size_t columns, double* out) {
    for (std::size_t f = 0; f < columns; ++f) {
        while (p < end && is_blank(*p)) ++p;
        if (p + 1 < end && *p == '+' && p[1] != '-') ++p;
        if (const char* q = parse_plain_decimal(p, end, out[f])) {
            p = q;
        } else {
            const auto [r, ec] = std::from_chars(p, end, out[f]);
            if (ec != std::errc()) return false;
            p = r;
        }
        while (p < end && is_blank(*p)) ++p;
        if (f + 1 < columns) {
            if (p == end || *p != ',') return false;
            ++p;
        }
    }
    return p == end;
}

/// Slow path: what is wrong with a line the fast path refused.
std::string diagnose(std::string_view line, std::size_t columns) {
    const std::size_t count = 1 + static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
    if (count != columns)
        return "expected " + std::to_string(columns) + " comma-separated numbers, got " + std::to_string(count);
    for (std::size_t i = 0; i < columns; ++i) {
        const auto comma = line.find(',');
        const std::string_view field = trim(line.substr(0, comma));
        double value = 0;
        const std::errc ec = parse_field(field, value);
        const std::string where = "field " + std::to_string(i + 1) + ": ";
        if (ec == std::errc::result_out_of_range) return where + "out of range: \"" + std::string(field) + "\"";
        if (ec != std::errc()) return where + "not a number: \"" + std::string(field) + "\"";
        line.remove_prefix(comma == std::string_view::npos ? line.size() : comma + 1);
    }
    return "not a ray line";
}

/// The next line of `text` (without its '\n'), trimmed; advances `text` past it.
std::string_view next_line(std::string_view& text) {
    const auto newline = text.find('\n');
    const std::string_view line = text.substr(0, newline);
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    return trim(line);
}

bool is_ray_line(std::string_view trimmed) { return !trimmed.empty() && trimmed.front() != '#'; }

}  // namespace

std::size_t first_ray_columns(std::string_view text) noexcept {
    while (!text.empty()) {
        const std::string_view line = next_line(text);
        if (is_ray_line(line)) return 1 + static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
    }
    return 0;
}

std::optional<RayLineError> parse_ray_lines(std::string_view text, std::size_t columns, std::vector<double>& rows) {
    std::size_t line_number = 0;
    while (!text.empty()) {
        const std::string_view line = next_line(text);
        ++line_number;
        if (!is_ray_line(line)) continue;
        const std::size_t at = rows.size();
        rows.resize(at + columns);
        if (!parse_line_fast(line.data(), line.data() + line.size(), columns, rows.data() + at)) {
            rows.resize(at);
            return RayLineError{line_number, diagnose(line, columns)};
        }
    }
    return std::nullopt;
}

}  // namespace lanecast::scenefile
