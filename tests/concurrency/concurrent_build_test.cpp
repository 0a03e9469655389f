// Scenes built on eight threads at once equal scenes built one after another: the same
// description, the same acceleration choice, the same answers (docs/design.md §17).
#include "concurrency_support.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace {

using namespace lanecast;
using namespace lanecast::concurrency;

constexpr std::uint64_t kBuildSeed = 0x5eedb11d;

/// Thread i's scene: sizes on both sides of the BVH crossover, every acceleration choice.
SceneBuilder builder_for(int i) {
    constexpr Accel kAccels[] = {Accel::automatic, Accel::none, Accel::bvh};
    return random_builder(kBuildSeed + std::uint64_t(i), 8 + 70 * i, kAccels[i % 3]);
}

TEST(ConcurrentBuild, EightThreadsBuildWhatOneThreadBuilds) {
    std::vector<std::string> expected_describe(kThreads), actual_describe(kThreads);
    std::vector<Answers<double>> expected(kThreads), actual(kThreads);
    std::vector<std::vector<Ray<double>>> rays(kThreads);
    for (int i = 0; i < kThreads; ++i) {
        rays[std::size_t(i)] = random_rays<double>(kBuildSeed + 1000 + std::uint64_t(i), 256);
        const auto scene = builder_for(i).build();
        ASSERT_TRUE(scene) << scene.error();
        expected_describe[std::size_t(i)] = scene->describe();
        expected[std::size_t(i)] = query_all<double>(*scene, rays[std::size_t(i)]);
    }
    run_together(kThreads, [&](int i) {
        for (int rep = 0; rep < 2; ++rep) {
            const auto scene = builder_for(i).build();
            if (!scene) return;  // reported below: describe() stays empty
            actual_describe[std::size_t(i)] = scene->describe();
            actual[std::size_t(i)] = query_all<double>(*scene, rays[std::size_t(i)]);
        }
    });
    for (int i = 0; i < kThreads; ++i) {
        EXPECT_EQ(actual_describe[std::size_t(i)], expected_describe[std::size_t(i)]) << "thread " << i;
        EXPECT_TRUE(same_bits(expected[std::size_t(i)], actual[std::size_t(i)])) << "seed " << kBuildSeed << ", thread " << i;
    }
}

// One builder shared read-only by every thread (build() is const).
TEST(ConcurrentBuild, OneBuilderBuiltFromEightThreads) {
    const SceneBuilder builder = random_builder(kBuildSeed + 7, 150, Accel::bvh);
    const std::vector<Ray<float>> rays = random_rays<float>(kBuildSeed + 8, 256);
    const Answers<float> expected = query_all<float>(builder.build().value(), rays);
    std::vector<Answers<float>> actual(kThreads);
    run_together(kThreads, [&](int i) {
        const auto scene = builder.build(Precisions::float_only);
        if (scene) actual[std::size_t(i)] = query_all<float>(*scene, rays);
    });
    for (int i = 0; i < kThreads; ++i)
        EXPECT_TRUE(same_bits(expected, actual[std::size_t(i)])) << "seed " << kBuildSeed + 7 << ", thread " << i;
}

}  // namespace
