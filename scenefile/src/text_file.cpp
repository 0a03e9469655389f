#include <scenefile/text_file.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace lanecast::scenefile {
namespace {

int close_unless_stdin(std::FILE* f) { return f == stdin ? 0 : std::fclose(f); }

}  // namespace

std::string input_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

Expected<std::string> read_text_file(const std::string& path) {
    const std::string name = input_name(path);
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(path == "-" ? stdin : std::fopen(path.c_str(), "rb"),
                                                         &close_unless_stdin);
    if (!file) return Expected<std::string>::failure(name + ": cannot open: " + std::strerror(errno));
    std::string text;
    char buffer[1 << 16];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) text.append(buffer, n);
    if (std::ferror(file.get()) != 0)
        return Expected<std::string>::failure(name + ": cannot read: " + std::strerror(errno));
    return text;
}

}  // namespace lanecast::scenefile
