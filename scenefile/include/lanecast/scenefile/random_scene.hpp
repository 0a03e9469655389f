#pragma once
/// \file random_scene.hpp
/// Seeded procedural scenes whose contents are identical on every platform and compiler.
#include <lanecast/scenefile/scene_file.hpp>

#include <cstddef>
#include <cstdint>

namespace lanecast::scenefile {

/// splitmix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
/// OOPSLA 2014; constants of Vigna's reference code). Pure 64-bit integer arithmetic, so the
/// sequence is the same everywhere (std:: distributions are not portable).
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) noexcept : state_(seed) {}
    /// The next 64 random bits.
    [[nodiscard]] std::uint64_t next() noexcept;
    /// Uniform in [0, 1): the top 53 bits times 2^-53 (exact, no rounding).
    [[nodiscard]] double uniform() noexcept;
    /// lo + (hi − lo)·uniform(), in [lo, hi] (correctly rounded IEEE operations only).
    [[nodiscard]] double uniform(double lo, double hi) noexcept;

private:
    std::uint64_t state_;
};

/// `count` spheres for a 400×400 view with pixel size 0.5 (window x, y in [−100, 100]):
/// centres uniform over the window in x and y and over [−200, 50] in z (all below zw = 100),
/// radii uniform in [0.5, 1.5] (disks 2–6 pixels across), colours uniform in [0.2, 1] per
/// component, black background. Named "random-<count>"; same `seed`, same scene.
[[nodiscard]] SceneDescription make_random_scene(std::size_t count, std::uint64_t seed);

}  // namespace lanecast::scenefile
