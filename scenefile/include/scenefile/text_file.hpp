#pragma once
/// \file text_file.hpp
/// Reading a whole input file, with errors that name it; "-" is standard input.
#include <lanecast/status.hpp>

#include <string>

namespace lanecast::scenefile {

/// What messages call the input `path`: "<stdin>" for "-", else the path itself.
[[nodiscard]] std::string input_name(const std::string& path);

/// The bytes of the file at `path` ("-" = all of standard input). Errors: "PATH: cannot
/// open: No such file or directory", "PATH: cannot read: Is a directory", "<stdin>: cannot read: ...".
[[nodiscard]] Expected<std::string> read_text_file(const std::string& path);

}  // namespace lanecast::scenefile
