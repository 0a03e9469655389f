#include "render_progress.hpp"

#include <chrono>
#include <system_error>

namespace lanecast::cli {

RenderProgress::RenderProgress(bool enabled, double total) : progress_(enabled, total, "lanecast render") {
    if (!enabled) return;
    try {
        thread_ = std::thread([this] { run(); });
    } catch (const std::system_error&) {  // no thread to spare: the render goes on unreported
    }
}

RenderProgress::~RenderProgress() { stop(false); }

void RenderProgress::run() {
    for (;;) {
        {
            std::unique_lock lock(mutex_);
            if (wake_.wait_for(lock, std::chrono::milliseconds(100), [this] { return over_; })) return;
        }
        const std::uint64_t now = done_.load(std::memory_order_relaxed);
        progress_.advance(std::size_t(now - reported_), double(now));
        reported_ = now;
    }
}

void RenderProgress::stop(bool completed) {
    if (!thread_.joinable()) return;
    {
        const std::lock_guard lock(mutex_);
        over_ = true;
    }
    wake_.notify_one();
    thread_.join();
    // The thread has ended: Progress is this thread's alone now.
    const std::uint64_t now = done_.load(std::memory_order_relaxed);
    progress_.advance(std::size_t(now - reported_), double(now));
    reported_ = now;
    if (completed) progress_.finish();
    else progress_.end_line();
}

}  // namespace lanecast::cli
