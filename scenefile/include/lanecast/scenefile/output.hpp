#pragma once
/// \file output.hpp
/// Where a command's result goes: a file, replaced atomically (AtomicFile), or standard
/// output for "-", written as it is produced.
#include <lanecast/scenefile/atomic_file.hpp>

#include <cstdio>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace lanecast::scenefile {

/// An AtomicFile, or standard output when the path is "-".
class Output {
public:
    /// Creates the temporary file for a path; nothing to create for "-".
    [[nodiscard]] static Expected<Output> open(const std::string& path);

    [[nodiscard]] std::FILE* stream() const noexcept { return file_ ? file_->stream() : stdout; }
    /// "<stdout>" for "-", else the path.
    [[nodiscard]] const std::string& name() const noexcept { return name_; }
    [[nodiscard]] bool is_stdout() const noexcept { return !file_.has_value(); }

    /// Writes all of `size` bytes. Error: "NAME: cannot write file: REASON".
    [[nodiscard]] Error write(const void* data, std::size_t size);
    /// The offset the next write goes to, if the bytes written from there can be rewritten in
    /// place later (a regular file, or standard output redirected to one not opened to append);
    /// nothing for a pipe, a terminal or a device. For a header whose contents are known last.
    [[nodiscard]] std::optional<std::int64_t> rewritable_offset() const;
    /// Overwrites `size` bytes at `offset` (from rewritable_offset, with as many bytes written
    /// since), then goes on writing at the end. Error: "NAME: cannot write file: REASON".
    [[nodiscard]] Error rewrite(std::int64_t offset, const void* data, std::size_t size);
    /// A file: AtomicFile::commit. Standard output: flush, and report any earlier write error.
    [[nodiscard]] Error commit();

private:
    Output(std::optional<AtomicFile> file, std::string name) : file_(std::move(file)), name_(std::move(name)) {}
    std::optional<AtomicFile> file_;
    std::string name_;
};

}  // namespace lanecast::scenefile
