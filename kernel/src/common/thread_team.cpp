#include "common/thread_team.hpp"

#include <lanecast/threads.hpp>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

namespace lanecast::detail {
namespace {

/// The limits that can refuse a thread: RLIMIT_NPROC (none when unlimited, or when the real user
/// is root: the kernel's exemption) and RLIMIT_AS (each thread maps its stack).
struct Limits {
    rlim_t nproc = RLIM_INFINITY, as = RLIM_INFINITY;
    [[nodiscard]] bool any() const noexcept { return nproc != RLIM_INFINITY || as != RLIM_INFINITY; }
    bool operator==(const Limits&) const = default;
};

Limits limits_now() noexcept {
    Limits l;
    rlimit r{};
    if (::getuid() != 0 && ::getrlimit(RLIMIT_NPROC, &r) == 0) l.nproc = r.rlim_cur;
    if (::getrlimit(RLIMIT_AS, &r) == 0) l.as = r.rlim_cur;
    return l;
}

/// The largest team started under `limits` so far: a smaller or equal one is not probed again
/// (a probe costs tens of microseconds a thread, a small render about as much).
struct Proven {
    std::mutex lock;
    Limits limits;
    int team = 1;
};
Proven g_proven;

/// This process's thread count (/proc/self/stat, field 20), or -1 when it cannot be read.
long threads_now() noexcept {
    const int fd = ::open("/proc/self/stat", O_RDONLY | O_CLOEXEC);
    if (fd < 0) return -1;
    char text[1024];
    const ssize_t n = ::read(fd, text, sizeof text - 1);
    ::close(fd);
    if (n <= 0) return -1;
    text[n] = '\0';
    const char* p = std::strrchr(text, ')');  // the command name may hold spaces and ')'
    // Fields 3.. follow ") "; num_threads is field 20, the 18th after the name.
    for (int field = 3; p != nullptr && field <= 20; ++field) p = std::strchr(p + 1, ' ');
    return p != nullptr ? std::strtol(p + 1, nullptr, 10) : -1;
}

extern "C" void* wait_for_release(void* gate) {
    auto& open = *static_cast<std::atomic<bool>*>(gate);
    while (!open.load(std::memory_order_acquire)) open.wait(false, std::memory_order_acquire);
    return nullptr;
}

}  // namespace

TeamProbe probe_team(int team) noexcept {
    if (team <= 1) return {1, 0};
    team = std::min(team, kMaxThreads);
    const Limits limits = limits_now();
    if (!limits.any()) return {team, 0};
    {
        std::lock_guard hold(g_proven.lock);
        if (g_proven.limits == limits && team <= g_proven.team) return {team, 0};
    }
    const long before = threads_now();
    std::atomic<bool> open{false};
    pthread_t ids[kMaxThreads];
    int started = 0, error = 0;
    while (started < team - 1 && (error = ::pthread_create(&ids[started], nullptr, wait_for_release, &open)) == 0)
        ++started;
    open.store(true, std::memory_order_release);
    open.notify_all();
    for (int i = 0; i < started; ++i) ::pthread_join(ids[i], nullptr);
    // A joined thread still counts against RLIMIT_NPROC until the kernel releases it, just
    // after its thread count drops: wait for that (bounded, in case other threads start).
    for (int spin = 0; spin < 10000 && before > 0 && threads_now() > before; ++spin) ::sched_yield();
    std::lock_guard hold(g_proven.lock);
    if (g_proven.limits != limits) g_proven.limits = limits, g_proven.team = 1;
    if (error == 0) g_proven.team = std::max(g_proven.team, team);
    return {started + 1, error};
}

}  // namespace lanecast::detail
