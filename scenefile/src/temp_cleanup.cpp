#include "temp_cleanup.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>

#include <unistd.h>

namespace lanecast::scenefile::detail {
namespace {

constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;

enum : int { kFree = 0, kFilling = 1, kLive = 2 };

/// A path is published by storing kLive after the bytes are written; the handler reads only
/// kLive slots. std::atomic<int> is lock-free on every target we build for (checked below), so
/// loading it in a handler is async-signal-safe.
struct Slot {
    std::atomic<int> state{kFree};
    char path[kPathMax];
};
static_assert(std::atomic<int>::is_always_lock_free);

Slot g_slots[kSlots];

constexpr int kCleanedSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_temps_and_reraise(int sig) {
    const int saved = errno;
    for (Slot& s : g_slots)
        if (s.state.load(std::memory_order_acquire) == kLive) ::unlink(s.path);
    // Back to the default action, then re-raise: the process ends by `sig` as it would have
    // without us (exit status 128 + sig in a shell). sig is blocked while we run, so it is
    // delivered as soon as the handler returns.
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    ::sigaction(sig, &dfl, nullptr);
    ::raise(sig);
    errno = saved;
}

void install_once() noexcept {
    struct sigaction old {};
    if (::sigaction(SIGXFSZ, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) {
        struct sigaction ign {};
        ign.sa_handler = SIG_IGN;
        sigemptyset(&ign.sa_mask);
        ::sigaction(SIGXFSZ, &ign, nullptr);
    }
    struct sigaction handler {};
    handler.sa_handler = remove_temps_and_reraise;
    sigemptyset(&handler.sa_mask);
    for (int sig : kCleanedSignals) sigaddset(&handler.sa_mask, sig);  // one cleanup at a time
    for (int sig : kCleanedSignals)
        if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL && !(old.sa_flags & SA_SIGINFO))
            ::sigaction(sig, &handler, nullptr);
}

}  // namespace

void install_cleanup_handlers() noexcept {
    static std::once_flag once;
    std::call_once(once, install_once);
}

int remember_temp(const char* path) noexcept {
    const std::size_t len = std::strlen(path);
    if (len >= kPathMax) return -1;
    for (int i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (!g_slots[i].state.compare_exchange_strong(expected, kFilling, std::memory_order_acquire)) continue;
        std::memcpy(g_slots[i].path, path, len + 1);
        g_slots[i].state.store(kLive, std::memory_order_release);
        return i;
    }
    return -1;
}

void forget_temp(int slot) noexcept {
    if (slot >= 0 && slot < kSlots) g_slots[slot].state.store(kFree, std::memory_order_release);
}

}  // namespace lanecast::scenefile::detail
