#include <lanecast/scenefile/same_file.hpp>

#include <filesystem>
#include <optional>

#include <sys/stat.h>
#include <unistd.h>

namespace lanecast::scenefile {
namespace {

namespace fs = std::filesystem;

/// The file a path names: its device and inode if it exists, else its canonical path.
struct Identity {
    std::optional<std::pair<dev_t, ino_t>> inode;
    std::string path;
};

/// `p` with every symbolic link in its last component followed, dangling ones too (at most 40,
/// as the kernel's own limit).
fs::path follow_links(fs::path p) {
    std::error_code ec;
    for (int hop = 0; hop < 40 && fs::is_symlink(p, ec); ++hop) {
        const fs::path target = fs::read_symlink(p, ec);
        if (ec) break;
        p = target.is_absolute() ? target : p.parent_path() / target;
    }
    return p;
}

Identity identity(const std::string& path) {
    struct stat st {};
    if (path == "-" ? ::fstat(STDOUT_FILENO, &st) == 0 : ::stat(path.c_str(), &st) == 0)
        return {std::pair{st.st_dev, st.st_ino}, {}};
    if (path == "-") return {};
    std::error_code ec;
    const fs::path absolute = fs::absolute(follow_links(path), ec);
    if (ec) return {};
    return {std::nullopt, fs::weakly_canonical(absolute, ec).lexically_normal().string()};
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
    if (a == b) return true;
    const Identity x = identity(a), y = identity(b);
    if (x.inode || y.inode) return x.inode == y.inode;
    return !x.path.empty() && x.path == y.path;
}

}  // namespace lanecast::scenefile
