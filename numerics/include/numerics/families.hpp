#pragma once
/// \file families.hpp
/// The case families of docs/design.md §8, each a seeded generator that can be drawn in the
/// modes its geometry allows (e.g. NaN inputs cannot be pixel rays of a view plane).
#include <numerics/case_set.hpp>

#include <cstdint>
#include <string_view>
#include <vector>

namespace numerics {

/// The huge-near family's sphere radius and camera height above its surface (docs/design.md §6).
inline constexpr double kHugeRadius = 1e6;
inline constexpr double kHugeHeight = 1;

/// Draws a family in `mode` from `seed`. Precondition: `mode` is one of the family's modes.
using Generator = Family (*)(Mode mode, std::uint64_t seed);

/// A family: its name (as printed in tables), generator, the modes it supports and a
/// one-line description.
struct FamilyInfo {
    const char* name;
    Generator make;
    std::vector<Mode> modes;
    const char* what;
};

/// Every family, in report order: regular, far-small, huge-near, tangent, surface-origin,
/// grazing-axis, grazing-oblique, unnormalized, nonfinite, overflow.
[[nodiscard]] const std::vector<FamilyInfo>& families();

/// The family called `name`, or nullptr.
[[nodiscard]] const FamilyInfo* find_family(std::string_view name) noexcept;

/// The fixed seed a family is drawn from by the tests and the report (the bounds the tests
/// assert were measured with it): a hash of the name and the mode.
[[nodiscard]] std::uint64_t default_seed(std::string_view name, Mode mode) noexcept;

}  // namespace numerics
