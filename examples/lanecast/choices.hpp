#pragma once
/// \file choices.hpp
/// The names the command line accepts for the kernel's enumerations.
#include <lanecast/render.hpp>
#include <lanecast/scene.hpp>

#include <string>
#include <vector>

namespace lanecast::cli {

/// "float" | "double".
[[nodiscard]] const std::vector<std::string>& precision_names();
/// "stable" | "textbook".
[[nodiscard]] const std::vector<std::string>& quadratic_names();
/// "colour" | "color" | "depth" | "normal" | "id".
[[nodiscard]] const std::vector<std::string>& tracer_names();
/// "max-to-one" | "clamp".
[[nodiscard]] const std::vector<std::string>& tone_names();
/// "best" | "sse4.2" | "avx2" | "avx512".
[[nodiscard]] const std::vector<std::string>& isa_names();

/// Conversions. Precondition: `name` is one of the names above (CLI11's IsMember checks it);
/// anything else maps to the default.
[[nodiscard]] Precision to_precision(const std::string& name);
[[nodiscard]] Quadratic to_quadratic(const std::string& name);
[[nodiscard]] Tracer to_tracer(const std::string& name);
[[nodiscard]] ToneMap to_tone(const std::string& name);
[[nodiscard]] Isa to_isa(const std::string& name);

/// The scene precisions a query of precision `p` needs (float_only or double_only).
[[nodiscard]] Precisions precisions_for(Precision p);

}  // namespace lanecast::cli
