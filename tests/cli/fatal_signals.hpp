#pragma once
/// \file fatal_signals.hpp
/// The signals the fatal-path tests send (docs/design.md §17): every catchable signal whose
/// default action ends the process (signal(7)), listed here, not taken from the code under test.
#include "sanitized.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <string>
#include <vector>

namespace lanecast::testing {

inline std::vector<int> fatal_signals() {
    return {SIGINT,  SIGTERM, SIGHUP,  SIGQUIT, SIGUSR1, SIGUSR2, SIGXCPU, SIGXFSZ,   SIGALRM,  SIGVTALRM, SIGPROF, SIGPIPE,
            SIGABRT, SIGSEGV, SIGBUS,  SIGFPE,  SIGILL,  SIGTRAP, SIGSYS,  SIGPOLL,   SIGPWR,   SIGSTKFLT, SIGRTMIN, SIGRTMAX};
}

/// Why `sig` cannot be tested here, or "": AddressSanitizer installs its own handlers for
/// SIGSEGV, SIGBUS and SIGFPE, and the cleanup leaves a handler already installed alone (it
/// reports and aborts instead). The plain Release run tests them.
inline std::string untestable_signal(int sig) {
    if (lctest::kSanitized && (sig == SIGSEGV || sig == SIGBUS || sig == SIGFPE))
        return std::string("the sanitizer handles SIG") + sigabbrev_np(sig) + " itself";
    return "";
}

/// "INT", "TERM", ..., "RTMIN", "RTMAX": the parameter's name in the test's name.
inline std::string signal_name(const ::testing::TestParamInfo<int>& p) {
    if (p.param == SIGRTMIN) return "RTMIN";
    if (p.param == SIGRTMAX) return "RTMAX";
    return sigabbrev_np(p.param);
}

}  // namespace lanecast::testing
