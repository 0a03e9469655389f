#include <lanecast/scenefile/atomic_file.hpp>

#include "temp_cleanup.hpp"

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

AtomicFile::AtomicFile(std::string target, std::string temp, std::FILE* file, int slot) noexcept
    : target_(std::move(target)), temp_(std::move(temp)), file_(file), slot_(slot) {}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : target_(std::move(other.target_)), temp_(std::move(other.temp_)),
      file_(std::exchange(other.file_, nullptr)), slot_(std::exchange(other.slot_, -1)) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
    if (this != &other) {
        discard();
        target_ = std::move(other.target_);
        temp_ = std::move(other.temp_);
        file_ = std::exchange(other.file_, nullptr);
        slot_ = std::exchange(other.slot_, -1);
    }
    return *this;
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
    if (file_ != nullptr) {
        std::fclose(file_);
        if (!temp_.empty()) std::remove(temp_.c_str());
        detail::forget_temp(std::exchange(slot_, -1));
        file_ = nullptr;
    }
}

Expected<AtomicFile> AtomicFile::create(const std::string& target) {
    detail::install_cleanup_handlers();
    // A device, FIFO or socket (/dev/full, /dev/stdout) is written in place: renaming a regular
    // file over it would replace the device node. Its write errors are reported all the same.
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
        std::FILE* device = std::fopen(target.c_str(), "wb");
        if (device == nullptr) return Expected<AtomicFile>::failure(failure(target, "cannot open file", errno));
        return AtomicFile(target, std::string(), device, -1);
    }
    std::string pattern = target + ".tmp-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) return Expected<AtomicFile>::failure(failure(target, "cannot create file", errno));
    std::string temp(name.data());
    // Registered before anything can fail, so a signal from here on removes the file.
    const int slot = detail::remember_temp(temp.c_str());
    if (::fchmod(fd, 0666 & ~current_umask()) != 0) {
        const int err = errno;
        ::close(fd);
        std::remove(temp.c_str());
        detail::forget_temp(slot);
        return Expected<AtomicFile>::failure(failure(target, "cannot set permissions", err));
    }
    std::FILE* file = ::fdopen(fd, "wb");
    if (file == nullptr) {
        const int err = errno;
        ::close(fd);
        std::remove(temp.c_str());
        detail::forget_temp(slot);
        return Expected<AtomicFile>::failure(failure(target, "cannot open file", err));
    }
    return AtomicFile(target, std::move(temp), file, slot);
}

Error AtomicFile::commit() {
    std::FILE* file = std::exchange(file_, nullptr);
    int err = 0;
    if (std::ferror(file) != 0) err = EIO;
    if (err == 0 && std::fflush(file) != 0) err = errno;
    const bool in_place = temp_.empty();
    if (err == 0 && !in_place && ::fsync(::fileno(file)) != 0) err = errno;
    if (std::fclose(file) != 0 && err == 0) err = errno;
    if (err == 0 && !in_place && std::rename(temp_.c_str(), target_.c_str()) != 0) err = errno;
    if (err != 0 && !in_place) std::remove(temp_.c_str());
    // Forgotten only now: a signal before the rename removes the temporary file, one after it
    // finds nothing to remove.
    detail::forget_temp(std::exchange(slot_, -1));
    if (err == 0) return std::nullopt;
    return failure(target_, "cannot write file", err);
}

void remove_pending_temps() noexcept { detail::remove_registered_temps(); }

Error write_file_atomic(const std::string& path, std::string_view contents) {
    auto file = AtomicFile::create(path);
    if (!file) return file.error();
    if (!contents.empty() && std::fwrite(contents.data(), 1, contents.size(), file->stream()) != contents.size())
        return path + ": cannot write file: " + std::strerror(errno);
    return file.value().commit();
}

}  // namespace lanecast::scenefile
