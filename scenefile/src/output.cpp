#include <lanecast/scenefile/output.hpp>

#include <cerrno>
#include <cstring>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>

namespace lanecast::scenefile {

Expected<Output> Output::open(const std::string& path) {
    if (path == "-") return Output(std::nullopt, "<stdout>");
    auto file = AtomicFile::create(path);
    if (!file) return Expected<Output>::failure(file.code(), file.error());
    return Output(std::move(file).value(), path);
}

Error Output::write(const void* data, std::size_t size) {
    if (size == 0 || std::fwrite(data, 1, size, stream()) == size) return std::nullopt;
    return name_ + ": cannot write file: " + std::strerror(errno);
}

std::optional<std::int64_t> Output::rewritable_offset() const {
    const int fd = fileno(stream());
    struct stat st{};
    if (fd < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
    const int flags = fcntl(fd, F_GETFL);
    if (flags < 0 || (flags & O_APPEND) != 0) return std::nullopt;  // every write would go to the end
    const off_t at = ftello(stream());
    return at < 0 ? std::nullopt : std::optional<std::int64_t>(at);
}

Error Output::rewrite(std::int64_t offset, const void* data, std::size_t size) {
    if (std::fflush(stream()) != 0 || fseeko(stream(), static_cast<off_t>(offset), SEEK_SET) != 0)
        return name_ + ": cannot write file: " + std::strerror(errno);
    if (auto err = write(data, size)) return err;
    if (fseeko(stream(), 0, SEEK_END) != 0) return name_ + ": cannot write file: " + std::strerror(errno);
    return std::nullopt;
}

Error Output::commit() {
    if (file_) return file_->commit();
    if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0)
        return name_ + ": cannot write: " + std::strerror(errno != 0 ? errno : EIO);
    return std::nullopt;
}

}  // namespace lanecast::scenefile
