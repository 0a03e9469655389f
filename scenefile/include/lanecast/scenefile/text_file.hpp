#pragma once
/// \file text_file.hpp
/// Reading a whole input file, with errors that name it; "-" is standard input.
#include <lanecast/status.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace lanecast::scenefile {

/// What a text input may not hold besides being unreadable (docs/design.md §17).
struct TextRules {
    /// More bytes than this is an error; reading stops one byte past it, so an endless input
    /// (`</dev/urandom`) costs at most this much memory.
    std::uint64_t max_bytes = std::numeric_limits<std::uint64_t>::max();
    /// A NUL byte anywhere is an error: nothing after one would be read otherwise.
    bool refuse_nul = false;
};

/// What messages call the input `path`: "<stdin>" for "-", else the path itself.
[[nodiscard]] std::string input_name(const std::string& path);

/// The error `rules` find in `text` (without the "NAME: " prefix), or "" when none:
/// "larger than the limit of 1073741824 bytes", "NUL byte at offset 57" (0-based, in bytes).
[[nodiscard]] std::string check_text(std::string_view text, const TextRules& rules);

/// The bytes of the file at `path` ("-" = all of standard input). Errors: "PATH: cannot
/// open: No such file or directory", "PATH: cannot read: Is a directory", "<stdin>: cannot read: ...",
/// "PATH: a path cannot hold a NUL byte", and those of check_text, found while reading: a NUL in
/// the first block of `</dev/zero` ends the read there.
[[nodiscard]] Expected<std::string> read_text_file(const std::string& path, const TextRules& rules = {});

}  // namespace lanecast::scenefile
