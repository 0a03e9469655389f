#include <scenefile/line_reader.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace lanecast::scenefile {

namespace {
constexpr std::size_t kMaxLine = std::size_t(64) << 20;
}  // namespace

bool LineReader::next(std::string& text, std::size_t& first_line, std::optional<std::string>& error) {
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
}

}  // namespace lanecast::scenefile
