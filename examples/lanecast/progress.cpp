#include "progress.hpp"

#include <utility>

#include <unistd.h>

namespace lanecast::cli {
namespace {

/// Lines at most this often (seconds): readable, and cheap next to the work.
constexpr double kInterval = 0.5;

}  // namespace

bool progress_wanted(bool asked, bool quiet) { return !quiet && (asked || isatty(STDERR_FILENO) == 1); }

Progress::Progress(bool enabled, double total, std::string what)
    : enabled_(enabled), terminal_(enabled && isatty(STDERR_FILENO) == 1), total_(total), what_(std::move(what)) {}

double Progress::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::advance(std::size_t rays, double consumed) {
    rays_ += rays;
    consumed_ = consumed;
    if (!enabled_) return;
    const double now = elapsed();
    if (now - last_line_ < kInterval) return;
    last_line_ = now;
    const double rate = double(rays_) / now;
    char line[160];
    int n = std::snprintf(line, sizeof line, "%s: %zu rays", what_.c_str(), rays_);
    if (total_ > 0 && consumed_ > 0) {
        const double done = consumed_ < total_ ? consumed_ / total_ : 1.0;
        n += std::snprintf(line + n, sizeof line - std::size_t(n), " (%.0f%%), %.3g Mrays/s, %.1f s left",
                           done * 100, rate * 1e-6, now * (1 - done) / done);
    } else {
        n += std::snprintf(line + n, sizeof line - std::size_t(n), ", %.3g Mrays/s", rate * 1e-6);
    }
    // On a terminal the line is rewritten in place; "\033[K" clears what a longer one left.
    std::fprintf(stderr, terminal_ ? "\r%s\033[K" : "%s\n", line);
    open_line_ = terminal_;
    std::fflush(stderr);
}

void Progress::finish() {
    if (!enabled_) return;
    const double now = elapsed();
    std::fprintf(stderr, "%s%s: %zu rays in %.2f s, %.3g Mrays/s\n", terminal_ ? "\r\033[K" : "", what_.c_str(), rays_,
                 now, now > 0 ? double(rays_) / now * 1e-6 : 0.0);
    std::fflush(stderr);
    open_line_ = false;
}

void Progress::end_line() {
    if (open_line_) std::fputc('\n', stderr);
    open_line_ = false;
}

}  // namespace lanecast::cli
