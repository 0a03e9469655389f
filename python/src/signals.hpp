#pragma once
/// \file signals.hpp
/// Python's signal handlers run during long calls (docs/design.md §16): the GIL is re-taken
/// briefly to call PyErr_CheckSignals, which runs the handlers only on the main thread (Ctrl-C's
/// default handler raises KeyboardInterrupt).
#include <atomic>
#include <functional>

#include <lanecast/status.hpp>

namespace lanecast::python {

/// Called without the GIL: takes it, runs the pending signal handlers and returns whether one
/// raised; its exception is then left set for the caller to throw (py::error_already_set)
/// once it holds the GIL again.
[[nodiscard]] bool signal_raised();

/// Runs job(stop) → Status on the calling thread's helper thread (one per calling thread, kept
/// for its lifetime) while the calling thread, its GIL released, looks at the signals every
/// kPollMilliseconds; when a handler raises, `stop` is set, the job is waited for (it must
/// return soon after `stop` reads true) and py::error_already_set is thrown. Called with the GIL
/// held. When no helper can be started the job runs on the caller, not interruptible.
[[nodiscard]] Status run_interruptibly(const std::function<Status(const std::atomic<bool>& stop)>& job);

/// How often run_interruptibly looks at the signals.
inline constexpr int kPollMilliseconds = 20;

}  // namespace lanecast::python
