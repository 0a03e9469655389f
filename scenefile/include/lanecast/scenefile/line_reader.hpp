#pragma once
/// \file line_reader.hpp
/// Reads a text stream in blocks of whole lines, so that a parser can work on one block while
/// the next is read: memory stays at about one block whatever the length of the input.
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

namespace lanecast::scenefile {

class LineReader {
public:
    /// Reads `in` (not owned) in blocks of about `block` bytes; `origin` names it in errors.
    LineReader(std::FILE* in, std::string origin, std::size_t block = std::size_t(1) << 20)
        : in_(in), origin_(std::move(origin)), block_(block) {}

    /// Replaces `text` with the next whole lines (the last line of the input may lack its
    /// '\n') and sets `first_line` to the number of the first of them (from 1). Returns false
    /// at the end of the input. A read error, a line longer than 64 MiB or running out of memory
    /// is put in `error` ("ORIGIN: cannot read: ...", "ORIGIN: line 3: out of memory reading a
    /// line (48.0 MiB read)") and the reader then stays at the end.
    bool next(std::string& text, std::size_t& first_line, std::optional<std::string>& error);

private:
    std::FILE* in_;
    std::string origin_;
    std::size_t block_;
    std::string carry_;       ///< the part of the last block after its last '\n'
    std::size_t line_ = 1;    ///< the number of the next line to hand out
    bool done_ = false;
};

}  // namespace lanecast::scenefile
