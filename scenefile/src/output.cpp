#include <lanecast/scenefile/output.hpp>

#include <cerrno>
#include <cstring>
#include <utility>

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

Error Output::commit() {
    if (file_) return file_->commit();
    if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0)
        return name_ + ": cannot write: " + std::strerror(errno != 0 ? errno : EIO);
    return std::nullopt;
}

}  // namespace lanecast::scenefile
