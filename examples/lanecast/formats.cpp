#include "formats.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace lanecast::cli {
namespace {

/// The extensions that name a format, lower case. Those the tool never writes are here so that
/// `-o out.jpg` is refused rather than given a PNG; any other extension names nothing.
constexpr std::array<std::pair<std::string_view, std::string_view>, 14> kNamed{{
    {".npy", "npy"}, {".csv", "CSV"}, {".txt", "CSV"}, {".png", "PNG"}, {".jpg", "JPEG"}, {".jpeg", "JPEG"},
    {".gif", "GIF"}, {".bmp", "BMP"}, {".tif", "TIFF"}, {".tiff", "TIFF"}, {".webp", "WebP"}, {".ppm", "PPM"},
    {".exr", "OpenEXR"}, {".json", "JSON"},
}};

/// The extension of the last path component, lower case ("" for none, "-", or ".hidden").
std::string extension(const std::string& path) {
    const auto slash = path.rfind('/');
    const std::string_view base = std::string_view(path).substr(slash == std::string::npos ? 0 : slash + 1);
    const auto dot = base.rfind('.');
    if (dot == std::string_view::npos || dot == 0) return "";
    std::string ext(base.substr(dot));
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

/// What the extension of `path` names, if anything; `ext` receives the extension.
std::optional<std::string_view> named_format(const std::string& path, std::string& ext) {
    ext = extension(path);
    for (const auto& [e, name] : kNamed)
        if (e == ext) return name;
    return std::nullopt;
}

}  // namespace

std::string_view format_name(Format f) { return f == Format::npy ? "npy" : "CSV"; }

Format to_format(std::string_view option_value) { return option_value == "npy" ? Format::npy : Format::csv; }

Format sniff_format(std::FILE* in) {
    const int first = std::fgetc(in);
    if (first == EOF) return Format::csv;  // empty: no rays, no answers, either way
    std::ungetc(first, in);
    return first == 0x93 ? Format::npy : Format::csv;
}

Expected<Format> answers_format(const std::string& path, std::optional<Format> given, std::string_view option,
                                std::string_view writer) {
    if (given) {
        const std::string why = check_extension(path, format_name(*given), option);
        if (!why.empty()) return Expected<Format>::failure(ErrorCode::invalid_argument, why);
        return *given;
    }
    std::string ext;
    const auto named = named_format(path, ext);
    if (!named || *named == "CSV") return Format::csv;
    if (*named == "npy") return Format::npy;
    return Expected<Format>::failure(ErrorCode::invalid_argument, path + ": the extension " + ext + " names " +
                                         std::string(*named) + ", but " + std::string(writer) +
                                         " writes CSV (.csv, .txt) or npy (.npy)");
}

std::string check_extension(const std::string& path, std::string_view written, std::string_view writer) {
    std::string ext;
    const auto named = named_format(path, ext);
    if (!named || *named == written) return "";
    return path + ": the extension " + ext + " names " + std::string(*named) + ", but " + std::string(writer) +
           " writes " + std::string(written);
}

}  // namespace lanecast::cli
