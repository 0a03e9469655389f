#pragma once
// printf-style formatting into a std::string, for the report's text outputs.
#include <cstdio>
#include <string>

namespace report {

/// std::snprintf into a string (lines longer than 1023 characters are cut).
template <class... Args>
[[nodiscard]] std::string format(const char* fmt, Args... args) {
    char buf[1024];
    std::snprintf(buf, sizeof buf, fmt, args...);
    return buf;
}

}  // namespace report
