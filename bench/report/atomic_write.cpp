#include "atomic_write.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace report {

std::string write_atomic(const std::string& path, const std::string& contents) {
    std::vector<char> temp(path.begin(), path.end());
    for (const char c : std::string(".tmp-XXXXXX")) temp.push_back(c);
    temp.push_back('\0');
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) return path + ": cannot create a temporary file: " + std::strerror(errno);
    // mkstemp creates the file 0600; give it the mode a plain open would (0666 & ~umask).
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    std::size_t done = 0;
    while (done < contents.size()) {
        const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const std::string err = path + ": write failed: " + std::strerror(errno);
            ::close(fd), ::unlink(temp.data());
            return err;
        }
        done += std::size_t(n);
    }
    const bool synced = ::fsync(fd) == 0;
    const bool closed = ::close(fd) == 0;
    if (!synced || !closed || std::rename(temp.data(), path.c_str()) != 0) {
        const std::string err = path + ": cannot finish writing: " + std::strerror(errno);
        ::unlink(temp.data());
        return err;
    }
    return "";
}

}  // namespace report
