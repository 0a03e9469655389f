#include "npy_rows.hpp"

#include <lanecast/scenefile/npy.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace lanecast::scenefile::detail {
namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

/// Opened without blocking and checked to be a regular file: a scene may name any path, and a
/// FIFO or /dev/stdin would hang the load.
Expected<File> open_regular(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return Expected<File>::failure(path + ": cannot open: " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        return Expected<File>::failure(path + ": not a regular file");
    }
    File file(::fdopen(fd, "rb"), &std::fclose);
    if (!file) {
        ::close(fd);
        return Expected<File>::failure(path + ": cannot open: " + std::strerror(errno));
    }
    return file;
}

}  // namespace

NpyRows::NpyRows(File file, std::string path, std::size_t rows, std::size_t columns, std::size_t item_size)
    : file_(std::move(file)), path_(std::move(path)), rows_(rows), columns_(columns), item_size_(item_size),
      buffer_(4096 * columns * item_size) {}

Expected<NpyRows> NpyRows::open(const std::string& path, std::size_t columns) {
    using Result = Expected<NpyRows>;
    auto file = open_regular(path);
    if (!file) return Result::failure(file.error());
    const auto header = read_npy_floats_header(file->get(), path);
    if (!header) return Result::failure(header.error());
    const auto& shape = header->shape;
    if (shape.size() != 2 || shape[1] != columns)
        return Result::failure(path + ": npy header: shape " + npy_shape_text(shape) + ": expected (N, " +
                               std::to_string(columns) + ")");
    return NpyRows(std::move(file).value(), path, shape[0], columns, header->item_size);
}

std::string NpyRows::truncated() const {
    return path_ + ": truncated data: shape " + npy_shape_text({rows_, columns_}) + " of '" +
           (item_size_ == 4 ? "<f4" : "<f8") + "' needs " + std::to_string(rows_ * columns_ * item_size_) + " bytes";
}

std::optional<std::string> NpyRows::next(double* row) {
    const std::size_t row_bytes = columns_ * item_size_;
    if (used_ == filled_) {
        filled_ = std::fread(buffer_.data(), 1, buffer_.size(), file_.get());
        used_ = 0;
        if (std::ferror(file_.get()) != 0) return path_ + ": cannot read: " + std::strerror(errno);
    }
    // The buffer is a whole number of rows and fread fills it except at the end of the file: less
    // than a row left means the data is shorter than the header says.
    if (filled_ - used_ < row_bytes) return truncated();
    const unsigned char* p = buffer_.data() + used_;
    for (std::size_t k = 0; k < columns_; ++k) {
        if (item_size_ == 4) {
            float f;
            std::memcpy(&f, p + 4 * k, 4);
            row[k] = f;
        } else {
            std::memcpy(&row[k], p + 8 * k, 8);
        }
    }
    used_ += row_bytes;
    return std::nullopt;
}

std::optional<std::string> NpyRows::finish() {
    if (used_ < filled_ || std::fgetc(file_.get()) != EOF)
        return path_ + ": bytes after the data of shape " + npy_shape_text({rows_, columns_});
    return std::nullopt;
}

}  // namespace lanecast::scenefile::detail
