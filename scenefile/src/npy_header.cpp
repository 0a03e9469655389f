// The .npy header: a small hand parser for the one Python dict literal NumPy writes (npy_writer.cpp
// writes it).
#include <lanecast/scenefile/npy.hpp>

#include <cctype>
#include <charconv>
#include <cstdint>
#include <optional>
#include <vector>

namespace lanecast::scenefile {
namespace {

using Rays = Expected<NpyRays>;
using Floats = Expected<NpyFloats>;

/// A cursor over the dict text; every reader skips leading white space.
struct Cursor {
    std::string_view s;
    void skip() { while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1); }
    bool take(char c) {
        skip();
        if (s.empty() || s.front() != c) return false;
        s.remove_prefix(1);
        return true;
    }
    std::optional<std::string> quoted() {
        skip();
        if (s.empty() || (s.front() != '\'' && s.front() != '"')) return std::nullopt;
        const auto end = s.find(s.front(), 1);
        if (end == std::string_view::npos) return std::nullopt;
        std::string text(s.substr(1, end - 1));
        s.remove_prefix(end + 1);
        return text;
    }
    std::optional<std::size_t> integer() {
        skip();
        std::size_t v = 0;
        const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc()) return std::nullopt;
        s.remove_prefix(static_cast<std::size_t>(p - s.data()));
        return v;
    }
    /// "(a, b, ...)" with an optional trailing comma; the text of it for messages.
    std::optional<std::vector<std::size_t>> tuple() {
        if (!take('(')) return std::nullopt;
        std::vector<std::size_t> dims;
        while (!take(')')) {
            const auto d = integer();
            if (!d) return std::nullopt;
            dims.push_back(*d);
            if (!take(',') && (skip(), s.empty() || s.front() != ')')) return std::nullopt;
        }
        return dims;
    }
};

std::uint32_t little_endian(const unsigned char* b, int n) {
    std::uint32_t v = 0;
    for (int i = n - 1; i >= 0; --i) v = (v << 8) | b[i];
    return v;
}

/// A rays array: shape (R, 6) or (R, 8).
Expected<NpyRays> rays_of(const NpyFloats& a) {
    if (a.shape.size() != 2 || (a.shape[1] != 6 && a.shape[1] != 8))
        return Rays::failure("shape " + npy_shape_text(a.shape) + ": expected (R, 6) or (R, 8)");
    return NpyRays{a.shape[0], a.shape[1], a.item_size};
}

}  // namespace

std::string npy_shape_text(const std::vector<std::size_t>& shape) {
    std::string t = "(";
    for (std::size_t i = 0; i < shape.size(); ++i) t += (i ? ", " : "") + std::to_string(shape[i]);
    return t + (shape.size() == 1 ? ",)" : ")");
}

Expected<NpyFloats> parse_npy_floats_dict(std::string_view dict) {
    Cursor c{dict};
    std::optional<std::string> descr;
    std::optional<bool> fortran;
    std::optional<std::vector<std::size_t>> shape;
    if (!c.take('{')) return Floats::failure("expected a dict");
    while (!c.take('}')) {
        const auto key = c.quoted();
        if (!key || !c.take(':')) return Floats::failure("expected 'key': value");
        if (*key == "descr") {
            if (!(descr = c.quoted())) return Floats::failure("descr: expected a string such as '<f8'");
        } else if (*key == "fortran_order") {
            c.skip();
            fortran = c.s.starts_with("True") ? std::optional(true) : c.s.starts_with("False") ? std::optional(false) : std::nullopt;
            if (!fortran) return Floats::failure("fortran_order: expected True or False");
            c.s.remove_prefix(*fortran ? 4 : 5);
        } else if (*key == "shape") {
            if (!(shape = c.tuple())) return Floats::failure("shape: expected a tuple of integers");
        } else {
            return Floats::failure("unknown key '" + *key + "'");
        }
        if (!c.take(',') && (c.skip(), c.s.empty() || c.s.front() != '}')) return Floats::failure("expected ',' or '}'");
    }
    if (!descr || !fortran || !shape) return Floats::failure("expected the keys 'descr', 'fortran_order' and 'shape'");
    if (*descr != "<f4" && *descr != "<f8")
        return Floats::failure("descr '" + *descr + "': expected '<f4' or '<f8' (little-endian float32 or float64)");
    if (*fortran) return Floats::failure("fortran_order True: expected C order (False)");
    return NpyFloats{*shape, *descr == "<f4" ? std::size_t(4) : std::size_t(8)};
}

Expected<NpyFloats> read_npy_floats_header(std::FILE* in, const std::string& origin) {
    unsigned char prefix[12];
    if (std::fread(prefix, 1, 10, in) != 10 || std::string_view(reinterpret_cast<char*>(prefix), 6) != "\x93NUMPY")
        return Floats::failure(origin + ": not a .npy file (no \\x93NUMPY magic)");
    const int major = prefix[6];
    if (major < 1 || major > 3)
        return Floats::failure(origin + ": npy format version " + std::to_string(major) + " (expected 1, 2 or 3)");
    const int len_bytes = major == 1 ? 2 : 4;
    if (len_bytes == 4 && std::fread(prefix + 10, 1, 2, in) != 2)
        return Floats::failure(origin + ": truncated npy header");
    const std::uint32_t length = little_endian(prefix + 8, len_bytes);
    if (length > (1u << 20)) return Floats::failure(origin + ": npy header longer than 1 MiB");
    std::string dict(length, '\0');
    if (std::fread(dict.data(), 1, length, in) != length) return Floats::failure(origin + ": truncated npy header");
    auto floats = parse_npy_floats_dict(dict);
    if (!floats) return Floats::failure(origin + ": npy header: " + floats.error());
    return floats;
}

Expected<NpyRays> parse_npy_rays_dict(std::string_view dict) {
    const auto floats = parse_npy_floats_dict(dict);
    if (!floats) return Rays::failure(floats.error());
    return rays_of(*floats);
}

Expected<NpyRays> read_npy_rays_header(std::FILE* in, const std::string& origin) {
    const auto floats = read_npy_floats_header(in, origin);
    if (!floats) return Rays::failure(floats.error());
    auto rays = rays_of(*floats);
    if (!rays) return Rays::failure(origin + ": npy header: " + rays.error());
    return rays;
}

}  // namespace lanecast::scenefile
