// lanecast::check_threads: the one range of thread counts (docs/design.md §17).
#include <lanecast/threads.hpp>

namespace lanecast {

std::string check_threads(int threads) {
    if (threads >= 0 && threads <= kMaxThreads) return {};
    return "threads: must be from 0 (all cores) to " + std::to_string(kMaxThreads) + ", got " + std::to_string(threads);
}

}  // namespace lanecast
