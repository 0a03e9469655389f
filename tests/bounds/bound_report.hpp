#pragma once
/// \file bound_report.hpp
/// The measured side of every asserted bound: with LANECAST_TEST_REPORT=1 a suite prints one
/// line per bound and sweep, "bound NAME measured X asserted Y", which tests/seed_sweep
/// collects over seeds 1..30 (maximum of X per NAME) to keep each bound within 4× of what is
/// measured.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace lanecast::bounds {

/// True when LANECAST_TEST_REPORT is set and not "0".
[[nodiscard]] inline bool report_enabled() {
    const char* s = std::getenv("LANECAST_TEST_REPORT");
    return s != nullptr && *s != '\0' && std::string(s) != "0";
}

/// Prints "bound NAME measured X asserted Y" when report_enabled(); blanks in `name` become '_'
/// and an "isa=…" word is dropped (every ISA shares a bound, so the sweep takes the maximum).
inline void report_bound(std::string name, double measured, double asserted) {
    if (!report_enabled()) return;
    if (const auto at = name.find("isa="); at != std::string::npos) {
        const auto end = name.find(' ', at);
        name.erase(at, end == std::string::npos ? std::string::npos : end + 1 - at);
    }
    for (char& c : name)
        if (c == ' ') c = '_';
    std::printf("bound %s measured %.6g asserted %.6g\n", name.c_str(), measured, asserted);
    std::fflush(stdout);
}

}  // namespace lanecast::bounds
