#pragma once
/// \file progress.hpp
/// Progress of long work on stderr (docs/design.md §11): rays done, rate and time left, at most
/// two lines a second, the last one ending with a newline. On a terminal each line replaces the
/// one before it ('\r'); elsewhere (`--progress` into a file or pipe) each is a line of its own.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace lanecast::cli {

/// Whether progress is shown: when asked (`--progress`) or stderr is a terminal, never `quiet`.
[[nodiscard]] bool progress_wanted(bool asked, bool quiet);

/// One run's progress reporter: counts the rays written and prints lines as it goes.
class Progress {
public:
    /// `enabled` false: prints nothing. `total`: the whole input in the units advance() counts
    /// (rays, or bytes of a CSV file), 0 when unknown (standard input): then no time left.
    /// `what` begins each line ("lanecast cast").
    Progress(bool enabled, double total, std::string what);

    /// `rays` more are done, and `consumed` units of the input are. Called by one thread at a
    /// time (the pipeline's writer, in input order).
    void advance(std::size_t rays, double consumed);
    /// The closing line, "lanecast cast: 1000000 rays in 0.52 s, 1.92 Mrays/s\n" (when enabled).
    void finish();
    /// Ends a line left open on a terminal, so that an error message starts a line of its own.
    void end_line();

private:
    [[nodiscard]] double elapsed() const;

    bool enabled_;
    bool terminal_;
    double total_;
    std::string what_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    double last_line_ = 0;  ///< elapsed() at the last line printed
    bool open_line_ = false;  ///< a terminal line without its newline yet
    std::size_t rays_ = 0;
    double consumed_ = 0;
};

}  // namespace lanecast::cli
