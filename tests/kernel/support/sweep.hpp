#pragma once
/// \file sweep.hpp
/// The randomized sweep of docs/design.md §7: object counts 0/1/7/8/9/17, spheres and planes
/// mixed in random insertion order, and active-lane masks of 0/1/7/8 lanes.
#include "random_scene.hpp"
#include "test_config.hpp"

#include <lanecast/lanecast.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>

namespace lctest {

/// The object counts of the sweep.
inline constexpr std::array<int, 6> kObjectCounts{0, 1, 7, 8, 9, 17};

/// Mask number k of the lane sweep: lanes_first(0/1/7/8) and random masks of 1, 7 and
/// 0..8 lanes (so every lane position is inactive and active in turn).
[[nodiscard]] lanecast::LaneMask sweep_mask(Rng& rng, int k);

/// One scene of the sweep: its objects and the seed its rays are drawn with.
struct SweepScene {
    int count;
    Mix mix;
    std::uint64_t seed;
    std::vector<ObjectDesc> objects;
    [[nodiscard]] std::string trace() const;  ///< "seed=… objects=7 mix=mixed"
};

/// The scenes of the sweep for the suite seed: the same for every config (so ISAs can be
/// compared), 1 empty, and per count ≥ 1 a scene of spheres, of planes and (count ≥ 2) mixed.
[[nodiscard]] std::vector<SweepScene> sweep_scenes(std::uint64_t seed);

/// Builds each sweep scene for `c` and calls body(scene, rng) under a SCOPED_TRACE naming
/// the seed, the object count and the mix; `rng` is seeded per scene.
template <class Body>
void for_each_sweep_scene(const Config& c, Body&& body) {
    for (const SweepScene& s : sweep_scenes(test_seed())) {
        SCOPED_TRACE(s.trace());
        auto scene = builder_for(s.objects, c).build();
        ASSERT_TRUE(scene.has_value()) << scene.error();
        Rng rng(s.seed);
        body(scene.value(), rng);
    }
}

}  // namespace lctest
