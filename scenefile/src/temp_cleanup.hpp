#pragma once
// Temporary output files that a fatal signal must not leave behind (docs/design.md §17).
// The registry is a fixed table of lock-free slots, so the signal handler that walks it only
// performs async-signal-safe work (atomic loads, unlink, sigaction, raise).

namespace lanecast::scenefile::detail {

/// Once per process: SIGXFSZ is ignored (so a write past RLIMIT_FSIZE fails with EFBIG instead of
/// killing the process), and SIGINT, SIGTERM and SIGHUP get a handler that unlinks every
/// registered file, restores the default action and re-raises, so the process still ends by that
/// signal. A signal whose disposition is not the default (a host's handler, or ignored) is left
/// alone. Thread-safe.
void install_cleanup_handlers() noexcept;

/// Records `path` for removal by the handler. Returns the slot to pass to forget_temp, or -1 when
/// the table is full or the path too long (the file is then removed only on normal paths).
[[nodiscard]] int remember_temp(const char* path) noexcept;

/// Drops slot `slot` (no-op for -1). Call after the file was renamed or removed.
void forget_temp(int slot) noexcept;

}  // namespace lanecast::scenefile::detail
