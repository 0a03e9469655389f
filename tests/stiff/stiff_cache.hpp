#pragma once
// Families with their quad references, computed once per (family, mode, precision) and
// shared by every test in the process (references depend only on the T-rounded inputs).
#include <numerics/evaluate.hpp>

#include <cstdint>
#include <string>
#include <string_view>

namespace stiff {

/// The seed family `name` is drawn from in `mode`: numerics::default_seed(name, mode), or with
/// LANECAST_TEST_SEED=s set, that seed mixed with s (SplitMix64), so that CI's commit-derived
/// seed moves the stiff families too. Printed in every family's SCOPED_TRACE.
[[nodiscard]] std::uint64_t family_seed(std::string_view name, numerics::Mode mode) noexcept;

/// The family `info` drawn in `mode` from family_seed(info.name, mode), with references in T;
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
