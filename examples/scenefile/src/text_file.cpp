#include <scenefile/text_file.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace lanecast::scenefile {

Expected<std::string> read_text_file(const std::string& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) return Expected<std::string>::failure(path + ": cannot open: " + std::strerror(errno));
    std::string text;
    char buffer[1 << 16];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) text.append(buffer, n);
    if (std::ferror(file.get()) != 0)
        return Expected<std::string>::failure(path + ": cannot read: " + std::strerror(errno));
    return text;
}

}  // namespace lanecast::scenefile
