#pragma once
// What every rejected input must get (DESIGN.md §11): one line that names its origin.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace lanecast_fuzz {

/// Aborts (a libFuzzer crash) when `message` is not one non-empty line starting with `prefix`.
inline void check_one_line_error(const std::string& message, const std::string& prefix) {
    const bool ok = message.size() > prefix.size() && message.compare(0, prefix.size(), prefix) == 0 &&
                    message.find('\n') == std::string::npos;
    if (!ok) {
        std::fprintf(stderr, "bad error message: \"%s\"\n", message.c_str());
        std::abort();
    }
}

}  // namespace lanecast_fuzz
