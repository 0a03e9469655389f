#include <lanecast/scenefile/line_reader.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>

namespace lanecast::scenefile {

namespace {
constexpr std::size_t kMaxLine = std::size_t(64) << 20;
}  // namespace

bool LineReader::next(std::string& text, std::size_t& first_line, std::optional<std::string>& error) try {
    if (done_) return false;
    text.assign(carry_);
    carry_.clear();
    for (;;) {
        const std::size_t old = text.size();
        text.resize(old + block_);
        const std::size_t n = std::fread(text.data() + old, 1, block_, in_);
        text.resize(old + n);
        if (n == 0) {
            done_ = true;
            if (std::ferror(in_) != 0) {
                error = origin_ + ": cannot read: " + std::strerror(errno != 0 ? errno : EIO);
                return true;
            }
            if (text.empty()) return false;
            break;
        }
        const auto last = text.rfind('\n');
        if (last != std::string::npos && last >= old) {
            carry_.assign(text, last + 1);
            text.resize(last + 1);
            break;
        }
        if (text.size() > kMaxLine) {
            done_ = true;
            error = origin_ + ": line " + std::to_string(line_) + ": longer than 64 MiB";
            return true;
        }
    }
    first_line = line_;
    line_ += static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    return true;
} catch (const std::bad_alloc&) {
    // The block's memory goes first, so that the message can be built.
    const std::size_t held = text.size();
    std::string().swap(text);
    std::string().swap(carry_);
    done_ = true;
    char mib[32];
    std::snprintf(mib, sizeof mib, "%.1f MiB", double(held) / double(1 << 20));
    error = origin_ + ": line " + std::to_string(line_) + ": out of memory reading a line (" + mib + " read)";
    return true;
}

}  // namespace lanecast::scenefile
