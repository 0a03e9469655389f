#pragma once
/// \file text_file.hpp
/// Reading a whole input file, with errors that name it.
#include <lanecast/status.hpp>

#include <string>

namespace lanecast::scenefile {

/// The bytes of the file at `path`. Errors: "PATH: cannot open: No such file or directory",
/// "PATH: cannot read: Is a directory".
[[nodiscard]] Expected<std::string> read_text_file(const std::string& path);

}  // namespace lanecast::scenefile
