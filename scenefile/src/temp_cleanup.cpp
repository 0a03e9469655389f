#include "temp_cleanup.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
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

/// Every signal whose default action ends the process and that a handler can catch (signal(7)),
/// besides the real-time ones (added at install). SIGKILL and SIGSTOP cannot be caught.
constexpr int kFatalSignals[] = {SIGHUP,  SIGINT,  SIGQUIT,   SIGILL,  SIGTRAP, SIGABRT, SIGBUS,  SIGFPE,
                                 SIGUSR1, SIGSEGV, SIGUSR2,   SIGPIPE, SIGALRM, SIGTERM, SIGSTKFLT,
                                 SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF, SIGPOLL, SIGPWR,  SIGSYS};

void unlink_live() noexcept {
    for (Slot& s : g_slots)
        if (s.state.load(std::memory_order_acquire) == kLive) ::unlink(s.path);
}

/// The kernel signals SIGXFSZ to the writer itself (SI_USER, its own pid) when a write passes
/// RLIMIT_FSIZE; returning lets that write fail with EFBIG, reported as an error. Any other
/// SIGXFSZ (from kill(1) or another process) ends the process like the other signals.
bool is_file_size_limit(int sig, const siginfo_t* info) noexcept {
    return sig == SIGXFSZ && info != nullptr && info->si_code == SI_USER && info->si_pid == ::getpid();
}

extern "C" void remove_temps_and_reraise(int sig, siginfo_t* info, void*) {
    const int saved = errno;
    if (is_file_size_limit(sig, info)) {
        errno = saved;
        return;
    }
    unlink_live();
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

extern "C" void remove_temps_at_exit() { unlink_live(); }

void install(int sig, const struct sigaction& handler) noexcept {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL && !(old.sa_flags & SA_SIGINFO))
        ::sigaction(sig, &handler, nullptr);
}

void install_once() noexcept {
    struct sigaction handler {};
    handler.sa_sigaction = remove_temps_and_reraise;
    handler.sa_flags = SA_SIGINFO | SA_RESTART;
    sigfillset(&handler.sa_mask);  // one cleanup at a time, whichever signals arrive
    for (int sig : kFatalSignals) install(sig, handler);
    for (int sig = SIGRTMIN; sig <= SIGRTMAX; ++sig) install(sig, handler);
    // exit() from anywhere (a library's fatal error, e.g. libgomp's) skips the destructors
    // that would remove the files.
    std::atexit(remove_temps_at_exit);
}

}  // namespace

void install_cleanup_handlers() noexcept {
    static std::once_flag once;
    std::call_once(once, install_once);
}

void remove_registered_temps() noexcept { unlink_live(); }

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
