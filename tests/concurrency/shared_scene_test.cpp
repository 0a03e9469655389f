// Eight std::threads query one shared Scene at once, in every way the API offers; each thread's
// answers must be the bits a single-threaded run gave (docs/design.md §17). Under the tsan
// preset this is also the data-race check of the query paths.
#include "concurrency_support.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace {

using namespace lanecast;
using namespace lanecast::concurrency;

template <class T>
class SharedScene : public ::testing::Test {};

struct PrecisionNames {
    template <class T>
    static std::string GetName(int) { return sizeof(T) == 4 ? "float" : "double"; }
};
using FloatTypes = ::testing::Types<float, double>;
TYPED_TEST_SUITE(SharedScene, FloatTypes, PrecisionNames);

constexpr std::uint64_t kSeed = 0x5eed0a10;

TYPED_TEST(SharedScene, EightThreadsAgreeWithOneThread) {
    using T = TypeParam;
    for (const Accel accel : {Accel::none, Accel::bvh}) {
        const auto scene = random_builder(kSeed, 300, accel).build();
        ASSERT_TRUE(scene) << scene.error();
        std::vector<std::vector<Ray<T>>> rays(kThreads);
        std::vector<Answers<T>> expected(kThreads), actual(kThreads);
        for (int i = 0; i < kThreads; ++i) {
            rays[std::size_t(i)] = random_rays<T>(kSeed + std::uint64_t(i), 512);
            expected[std::size_t(i)] = query_all<T>(*scene, rays[std::size_t(i)]);
            for (const int s : expected[std::size_t(i)].status) ASSERT_EQ(s, int(Status::ok)) << "thread " << i;
        }
        run_together(kThreads, [&](int i) {
            for (int rep = 0; rep < 2; ++rep) actual[std::size_t(i)] = query_all<T>(*scene, rays[std::size_t(i)]);
        });
        for (int i = 0; i < kThreads; ++i)
            EXPECT_TRUE(same_bits(expected[std::size_t(i)], actual[std::size_t(i)]))
                << "seed " << kSeed << ", thread " << i << ", accel " << (accel == Accel::bvh ? "bvh" : "none");
    }
}

// Every thread copies the handle, queries through its copy and drops it; the main thread's
// handle is released while the workers still hold theirs, so the last owner is a worker.
TYPED_TEST(SharedScene, HandlesCopiedAndDroppedAcrossThreads) {
    using T = TypeParam;
    std::optional<Scene> scene = random_builder(kSeed + 99, 64).build().value();
    const std::vector<Ray<T>> rays = random_rays<T>(kSeed + 100, 64);
    const Answers<T> expected = query_all<T>(*scene, rays);
    std::vector<Scene> copies(kThreads, *scene);
    scene.reset();
    std::vector<Answers<T>> actual(kThreads);
    run_together(kThreads, [&](int i) {
        const Scene mine = copies[std::size_t(i)];
        copies[std::size_t(i)] = random_builder(kSeed + 200 + std::uint64_t(i), 1).build().value();
        actual[std::size_t(i)] = query_all<T>(mine, rays);
    });
    for (int i = 0; i < kThreads; ++i)
        EXPECT_TRUE(same_bits(expected, actual[std::size_t(i)])) << "seed " << kSeed + 99 << ", thread " << i;
}

}  // namespace
