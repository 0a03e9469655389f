#include <lanecast/scenefile/png_writer.hpp>

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstring>
#include <cstddef>
#include <cstdio>
#include <vector>

namespace lanecast::scenefile {
namespace {

/// Where libpng's error callback leaves its message before longjmp-ing back to write_rows.
struct PngErrorSink {
    char message[256] = "libpng error";
    int os_error = 0;  ///< errno when libpng gave up (its "Write Error" follows a failed fwrite)
};

void on_png_error(png_structp png, png_const_charp message) {
    auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
    sink->os_error = errno;
    std::snprintf(sink->message, sizeof sink->message, "%s", message);
    png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

/// The libpng calls that can fail. No local is modified after setjmp and no object with a
/// destructor lives in this frame, so the longjmp from on_png_error is well defined.
/// Returns false after a libpng error.
bool write_rows(png_structp png, png_infop info, std::FILE* out, const Image8& image,
                png_bytep* rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_init_io(png, out);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height),
                 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    return true;
}

}  // namespace

Error write_png(std::FILE* out, const Image8& image, const std::string& label) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgb.size() != std::size_t(image.width) * std::size_t(image.height) * 3)
        return label + ": image size does not match its pixel buffer";
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    auto* base = const_cast<std::uint8_t*>(image.rgb.data());  // libpng's API is not const-correct
    for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = base + r * std::size_t(image.width) * 3;

    PngErrorSink sink;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error, on_png_warning);
    if (png == nullptr) return label + ": cannot initialise libpng";
    png_infop info = png_create_info_struct(png);
    const bool have_info = info != nullptr;
    const bool ok = have_info && write_rows(png, info, out, image, rows.data());
    png_destroy_write_struct(&png, have_info ? &info : nullptr);  // also nulls png and info
    if (!have_info) return label + ": cannot initialise libpng";
    if (!ok && sink.os_error != 0) return label + ": " + sink.message + ": " + std::strerror(sink.os_error);
    if (!ok) return label + ": " + sink.message;
    return std::nullopt;
}

Error save_png(const std::string& path, const Image8& image) {
    auto file = AtomicFile::create(path);
    if (!file) return file.error();
    if (auto err = write_png(file->stream(), image, path)) return err;
    return file.value().commit();
}

}  // namespace lanecast::scenefile
