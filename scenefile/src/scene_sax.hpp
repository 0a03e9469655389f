#pragma once
/// \file scene_sax.hpp
/// A scene file's JSON parsed in one pass, in time and memory linear in its size (issue 22):
/// nlohmann's parser drives our SAX handler, which builds the document itself. Its callback
/// parser, which the duplicate-key check used to need, rescans the enclosing array at the end of
/// every object: quadratic in the number of objects.
#include "json_fields.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace lanecast::scenefile::detail {

/// Receives the top-level "objects" array's element `index` once it is complete; `element` is
/// dropped when the sink returns.
using ElementSink = std::function<void(const Json& element, std::size_t index)>;

/// The document, with the top-level "objects" array left empty: its elements went to the sink.
struct StreamedDocument {
    Json root;
    std::size_t streamed = 0;  ///< how many elements of "objects" the sink received
};

/// "objects: more than the limit of N objects": the error for a scene beyond `max_objects`.
[[nodiscard]] std::string object_limit_error(std::uint64_t max_objects);

/// Parses `text` as one JSON value (nothing but whitespace after it). Throws FieldError with
/// the first error: nlohmann's own ("line 3, column 6: syntax error ...", "number overflow
/// parsing '1e400'"), "duplicate key \"radius\"" at any depth (nlohmann would keep the last
/// silently), or "objects: more than the limit of N objects" before element N is built.
[[nodiscard]] StreamedDocument parse_streamed(std::string_view text, std::uint64_t max_objects,
                                              const ElementSink& sink);

}  // namespace lanecast::scenefile::detail
