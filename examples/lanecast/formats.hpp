#pragma once
/// \file formats.hpp
/// Which format each file of a command holds (docs/design.md §11): inputs by their content,
/// outputs by an option or else by their extension, and an extension that names another format
/// than the one written is refused before anything runs.
#include <lanecast/status.hpp>

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

namespace lanecast::cli {

/// The formats of rays and answers.
enum class Format { csv, npy };

/// "CSV" or "npy", as messages name them.
[[nodiscard]] std::string_view format_name(Format f);
/// "csv" → csv, "npy" → npy (the values --format and --output-format accept).
[[nodiscard]] Format to_format(std::string_view option_value);

/// The format `in` holds, by its first byte: npy if it is 0x93, the first of the npy magic
/// "\x93NUMPY" (never the start of CSV text: not ASCII, nor a UTF-8 lead byte), else CSV. The
/// byte is pushed back (ungetc), so a pipe works; the npy reader checks the rest of the magic.
[[nodiscard]] Format sniff_format(std::FILE* in);

/// The format of answers written to `path`: `given` (set by `option`, e.g. "--output-format csv") when
/// set, else npy for a ".npy" name and CSV for anything else (".csv", ".txt", "-", no extension,
/// one that names no format). Refused, one line: an extension that names another format than
/// the one chosen ("x.npy: the extension .npy names npy, but --output-format csv writes CSV";
/// "out.png: the extension .png names PNG, but WRITER writes CSV (.csv, .txt) or npy (.npy)").
[[nodiscard]] Expected<Format> answers_format(const std::string& path, std::optional<Format> given,
                                              std::string_view option, std::string_view writer);

/// "" when the extension of `path` names `written` (e.g. "PNG") or no format at all, else why
/// not: "out.jpg: the extension .jpg names JPEG, but WRITER writes PNG".
[[nodiscard]] std::string check_extension(const std::string& path, std::string_view written, std::string_view writer);

}  // namespace lanecast::cli
