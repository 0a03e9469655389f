#pragma once
/// \file atomic_file.hpp
/// Output files that appear whole or not at all: written to a temporary file in the target's
/// directory, then renamed over the target (rename(2) is atomic within a file system).
#include <lanecast/status.hpp>

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

namespace lanecast::scenefile {

/// A one-line error message, or nothing on success.
using Error = std::optional<std::string>;

/// A temporary file "<target>.tmp-XXXXXX" that replaces `target` on commit() and is removed
/// otherwise (on destruction without commit, e.g. when a later step failed). Every catchable signal
/// that would end the process (SIGINT, SIGTERM, SIGQUIT, SIGPIPE, SIGXCPU, SIGABRT, ...) removes it
/// too, then ends the process by that signal, and so does exit(); the SIGXFSZ of a file-size limit
/// makes the write fail instead of killing the process (docs/design.md §17): the process's first
/// create() installs this for the signals that have their default action. A target that
/// exists and is neither a regular file nor a directory (a device such as /dev/full, a FIFO) is
/// written in place.
class AtomicFile {
public:
    /// Creates the temporary file (mode 0666 & ~umask). Error: "TARGET: cannot create ...".
    [[nodiscard]] static Expected<AtomicFile> create(const std::string& target);

    AtomicFile(AtomicFile&& other) noexcept;
    AtomicFile& operator=(AtomicFile&& other) noexcept;
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    ~AtomicFile();

    /// The open temporary file. Precondition: not committed.
    [[nodiscard]] std::FILE* stream() const noexcept { return file_; }
    [[nodiscard]] const std::string& target() const noexcept { return target_; }

    /// Flushes, syncs and closes the temporary file, then renames it over the target.
    /// On any failure the temporary file is removed and the target is left as it was.
    [[nodiscard]] Error commit();

private:
    AtomicFile(std::string target, std::string temp, std::FILE* file, int slot) noexcept;
    void discard() noexcept;

    std::string target_;
    std::string temp_;
    std::FILE* file_ = nullptr;
    int slot_ = -1;  ///< the temporary file's entry in the signal-cleanup table, or -1
};

/// Removes the temporary file of every AtomicFile neither committed nor destroyed yet; the
/// objects stay valid (a later commit fails). Async-signal-safe: for fatal paths that skip
/// destructors, such as a std::terminate handler.
void remove_pending_temps() noexcept;

/// Writes `contents` to `path` through an AtomicFile.
[[nodiscard]] Error write_file_atomic(const std::string& path, std::string_view contents);

}  // namespace lanecast::scenefile
