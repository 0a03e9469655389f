#include <scenefile/atomic_file.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace lanecast::scenefile {
namespace {

std::string failure(const std::string& target, const char* what, int err) {
    return target + ": " + what + ": " + std::strerror(err);
}

/// The process umask (read by setting and restoring it; the tool is single-threaded here).
mode_t current_umask() {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return mask;
}

}  // namespace

AtomicFile::AtomicFile(std::string target, std::string temp, std::FILE* file) noexcept
    : target_(std::move(target)), temp_(std::move(temp)), file_(file) {}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : target_(std::move(other.target_)), temp_(std::move(other.temp_)),
      file_(std::exchange(other.file_, nullptr)) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
    if (this != &other) {
        discard();
        target_ = std::move(other.target_);
        temp_ = std::move(other.temp_);
        file_ = std::exchange(other.file_, nullptr);
    }
    return *this;
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
    if (file_ != nullptr) {
        std::fclose(file_);
        std::remove(temp_.c_str());
        file_ = nullptr;
    }
}

Expected<AtomicFile> AtomicFile::create(const std::string& target) {
    std::string pattern = target + ".tmp-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) return Expected<AtomicFile>::failure(failure(target, "cannot create file", errno));
    std::string temp(name.data());
    if (::fchmod(fd, 0666 & ~current_umask()) != 0) {
        const int err = errno;
        ::close(fd);
        std::remove(temp.c_str());
        return Expected<AtomicFile>::failure(failure(target, "cannot set permissions", err));
    }
    std::FILE* file = ::fdopen(fd, "wb");
    if (file == nullptr) {
        const int err = errno;
        ::close(fd);
        std::remove(temp.c_str());
        return Expected<AtomicFile>::failure(failure(target, "cannot open file", err));
    }
    return AtomicFile(target, std::move(temp), file);
}

Error AtomicFile::commit() {
    std::FILE* file = std::exchange(file_, nullptr);
    int err = 0;
    if (std::ferror(file) != 0) err = EIO;
    if (err == 0 && std::fflush(file) != 0) err = errno;
    if (err == 0 && ::fsync(::fileno(file)) != 0) err = errno;
    if (std::fclose(file) != 0 && err == 0) err = errno;
    if (err == 0 && std::rename(temp_.c_str(), target_.c_str()) != 0) err = errno;
    if (err == 0) return std::nullopt;
    std::remove(temp_.c_str());
    return failure(target_, "cannot write file", err);
}

Error write_file_atomic(const std::string& path, std::string_view contents) {
    auto file = AtomicFile::create(path);
    if (!file) return file.error();
    if (!contents.empty() && std::fwrite(contents.data(), 1, contents.size(), file->stream()) != contents.size())
        return path + ": cannot write file: " + std::strerror(errno);
    return file.value().commit();
}

}  // namespace lanecast::scenefile
