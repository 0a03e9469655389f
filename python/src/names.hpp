#pragma once
/// \file names.hpp
/// The strings the Python API accepts for the kernel's enumerations (docs/design.md §16).
/// Each conversion raises ValueError naming the argument and the accepted values.
#include <lanecast/render.hpp>
#include <lanecast/scene.hpp>

#include <string>

namespace lanecast::python {

/// "stable" | "textbook".
[[nodiscard]] Quadratic to_quadratic(const std::string& name);
/// "both" | "float" | "double" (the precisions a scene is built for).
[[nodiscard]] Precisions to_precisions(const std::string& name);
/// "float" | "double" (the precision of one query). `argument` names the keyword in errors.
[[nodiscard]] Precision to_precision(const std::string& name);
/// "colour" | "color" | "depth" | "normal" | "id".
[[nodiscard]] Tracer to_tracer(const std::string& name);
/// "max-to-one" | "clamp" (as the tool's --tone).
[[nodiscard]] ToneMap to_tone(const std::string& name);

}  // namespace lanecast::python
