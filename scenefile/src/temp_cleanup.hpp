#pragma once
// Temporary output files that a fatal signal must not leave behind (docs/design.md §17).
// The registry is a fixed table of lock-free slots, so the signal handler that walks it only
// performs async-signal-safe work (atomic loads, unlink, sigaction, raise).

namespace lanecast::scenefile::detail {

/// Once per process: every catchable signal whose default action ends the process (SIGHUP,
/// SIGINT, SIGQUIT, SIGILL, SIGTRAP, SIGABRT, SIGBUS, SIGFPE, SIGUSR1, SIGSEGV, SIGUSR2, SIGPIPE,
/// SIGALRM, SIGTERM, SIGSTKFLT, SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF, SIGPOLL, SIGPWR, SIGSYS and
/// SIGRTMIN..SIGRTMAX) gets a handler that unlinks every registered file, restores the default
/// action and re-raises, so the process still ends by that signal; the SIGXFSZ the kernel sends
/// for a write past RLIMIT_FSIZE is let through, so that write fails with EFBIG instead. A signal
/// whose disposition is not the default (a host's handler, or ignored) is left alone. exit()
/// removes the registered files too (atexit). Thread-safe.
void install_cleanup_handlers() noexcept;

/// Unlinks every registered file now (async-signal-safe): for a terminate handler.
void remove_registered_temps() noexcept;

/// Records `path` for removal by the handler. Returns the slot to pass to forget_temp, or -1 when
/// the table is full or the path too long (the file is then removed only on normal paths).
[[nodiscard]] int remember_temp(const char* path) noexcept;

/// Drops slot `slot` (no-op for -1). Call after the file was renamed or removed.
void forget_temp(int slot) noexcept;

}  // namespace lanecast::scenefile::detail
