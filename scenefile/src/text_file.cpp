#include <lanecast/scenefile/text_file.hpp>

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace lanecast::scenefile {
namespace {

int close_unless_stdin(std::FILE* f) { return f == stdin ? 0 : std::fclose(f); }

std::string size_error(std::uint64_t max_bytes) {
    return "larger than the limit of " + std::to_string(max_bytes) + " bytes";
}

/// check_text for the block of the input that starts at byte `offset`.
std::string check_block(std::string_view block, std::uint64_t offset, const TextRules& rules) {
    if (rules.refuse_nul)
        if (const void* nul = std::memchr(block.data(), '\0', block.size()))
            return "NUL byte at offset " + std::to_string(offset + std::uint64_t(static_cast<const char*>(nul) - block.data()));
    if (offset + block.size() > rules.max_bytes) return size_error(rules.max_bytes);
    return "";
}

/// The size of a regular file, to refuse one beyond the limit before reading it and to read the
/// rest into one allocation (no doubling of the peak); 0 for pipes, terminals and the like.
std::uint64_t regular_file_size(std::FILE* file) {
    struct stat st {};
    if (::fstat(::fileno(file), &st) != 0 || !S_ISREG(st.st_mode) || st.st_size < 0) return 0;
    return std::uint64_t(st.st_size);
}

}  // namespace

std::string input_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

std::string check_text(std::string_view text, const TextRules& rules) {
    if (text.size() > rules.max_bytes) return size_error(rules.max_bytes);
    return check_block(text, 0, rules);
}

Expected<std::string> read_text_file(const std::string& path, const TextRules& rules) {
    using Result = Expected<std::string>;
    const std::string name = input_name(path);
    // fopen would stop at the NUL and open another file ("x.json\0.bak" opens x.json); the
    // message names the path up to the NUL, as a C string, so that it prints whole.
    if (path.find('\0') != std::string::npos)
        return Result::failure(std::string(name.c_str()) + ": a path cannot hold a NUL byte");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(path == "-" ? stdin : std::fopen(path.c_str(), "rb"),
                                                         &close_unless_stdin);
    if (!file) return Result::failure(name + ": cannot open: " + std::strerror(errno));
    const std::uint64_t size = regular_file_size(file.get());
    if (size > rules.max_bytes) return Result::failure(name + ": " + size_error(rules.max_bytes));
    std::string text;
    text.reserve(size);
    char buffer[1 << 16];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        if (const std::string err = check_block({buffer, n}, text.size(), rules); !err.empty())
            return Result::failure(name + ": " + err);
        text.append(buffer, n);
    }
    if (std::ferror(file.get()) != 0) return Result::failure(name + ": cannot read: " + std::strerror(errno));
    return text;
}

}  // namespace lanecast::scenefile
