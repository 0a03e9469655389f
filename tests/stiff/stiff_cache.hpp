#pragma once
// Families with their quad references, computed once per (family, mode, precision) and
// shared by every test in the process (references depend only on the T-rounded inputs).
#include <numerics/evaluate.hpp>

#include <string>

namespace stiff {

/// The family `info` drawn in `mode` from numerics::default_seed, with references in T;
/// nullptr (and `error` set) if a case does not build.
template <class T>
[[nodiscard]] const numerics::ReferencedFamily<T>* referenced(const numerics::FamilyInfo& info, numerics::Mode mode,
                                                              std::string& error);

/// "float" or "double".
template <class T>
[[nodiscard]] constexpr const char* precision_name() noexcept {
    return sizeof(T) == sizeof(float) ? "float" : "double";
}

/// "stable" or "textbook".
[[nodiscard]] const char* to_string(lanecast::Quadratic q) noexcept;

}  // namespace stiff
