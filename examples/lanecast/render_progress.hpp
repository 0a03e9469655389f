#pragma once
// `lanecast render --progress`: the renders' pixels reported on stderr while they run
// (docs/design.md §11). The library counts the pixels its hit pass has finished
// (RenderOptions::progress); a thread of the tool reads the count ten times a second and
// reports it through Progress, as `cast` reports rays.
#include "progress.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

namespace lanecast::cli {

class RenderProgress {
public:
    /// `enabled` false (or no thread to be had): reports nothing and counter() is null.
    /// `total`: the pixels of every render to come (hres·vres·repeats).
    RenderProgress(bool enabled, double total);
    ~RenderProgress();
    RenderProgress(const RenderProgress&) = delete;
    RenderProgress& operator=(const RenderProgress&) = delete;

    /// What RenderOptions::progress is set to.
    [[nodiscard]] std::atomic<std::uint64_t>* counter() noexcept { return thread_.joinable() ? &done_ : nullptr; }
    /// Stops reporting; `completed`: the closing line ("lanecast render: N rays in T s, R Mrays/s"),
    /// else only an open terminal line is ended (an error message follows). Idempotent.
    void stop(bool completed);

private:
    void run();

    Progress progress_;
    std::atomic<std::uint64_t> done_{0};
    std::mutex mutex_;
    std::condition_variable wake_;
    bool over_ = false;  ///< under mutex_: stop() was called
    std::uint64_t reported_ = 0;
    std::thread thread_;
};

}  // namespace lanecast::cli
