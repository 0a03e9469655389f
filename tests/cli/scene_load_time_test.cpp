// Scene files load in linear time (issue 22): nlohmann's callback parser, which the duplicate-key
// check once used, took 0.27 / 0.89 / 17.3 s for 20 000 / 40 000 / 200 000 spheres. Twice the
// objects must take at most 3× the CPU time: a generous bound that a quadratic parse exceeds
// at these sizes (about 3.6×) and that a linear one meets with room on a loaded machine (2×).
#include <lanecast/scenefile/scene_file.hpp>

#include <gtest/gtest.h>

#include <ctime>
#include <functional>
#include <string>

namespace {

using lanecast::scenefile::parse_scene;

/// The process's CPU time in seconds: other processes on a shared machine do not count.
double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

/// A scene whose objects are object(0), object(1), ..., object(count - 1).
std::string scene_of(std::size_t count, const std::function<std::string(std::size_t)>& object) {
    std::string json = "{\"objects\": [\n";
    for (std::size_t i = 0; i < count; ++i) json += (i ? ",\n" : "") + object(i);
    return json + "]}\n";
}

/// CPU seconds to parse `json`, the better of two runs (a page fault or a cache flushed by a
/// neighbour counts once at most), with the object count it must report or the error it must give.
double parse_seconds(const std::string& json, std::size_t objects, const std::string& error) {
    double best = 0;
    for (int run = 0; run < 2; ++run) {
        const double start = cpu_seconds();
        const auto d = parse_scene(json, "big.json");
        const double seconds = cpu_seconds() - start;
        best = run == 0 || seconds < best ? seconds : best;
        if (error.empty()) {
            EXPECT_TRUE(d) << d.error();
            EXPECT_EQ(d ? d->object_count : 0, objects);
        } else {
            EXPECT_EQ(d ? "" : d.error(), error);
        }
    }
    return best;
}

void expect_linear(const std::function<std::string(std::size_t)>& object, const std::string& error) {
    constexpr std::size_t kCount = 100000;
    const std::string once = scene_of(kCount, object);
    const std::string twice = scene_of(2 * kCount, object);
    const double t1 = parse_seconds(once, kCount, error);
    const double t2 = parse_seconds(twice, 2 * kCount, error);
    ::testing::Test::RecordProperty("seconds_1e5", std::to_string(t1));
    ::testing::Test::RecordProperty("seconds_2e5", std::to_string(t2));
    EXPECT_LE(t2, 3 * t1) << "10^5 objects: " << t1 << " s, 2*10^5: " << t2 << " s";
}

TEST(SceneLoadTime, TwiceTheSpheresAtMostThreeTimesTheTime) {
    // A different centre in each sphere, so that no layer could cache one.
    expect_linear([](std::size_t i) {
        return R"({"type": "sphere", "center": [)" + std::to_string(i) + R"(.5, -2.25, 3], "radius": 0.75, "color": [1, 0.5, 0]})";
    }, "");
}

// The issue's other case: empty objects (4 s for 10^5), every one an error, the first reported.
TEST(SceneLoadTime, TwiceTheEmptyObjectsAtMostThreeTimesTheTime) {
    expect_linear([](std::size_t) { return std::string("{}"); }, "big.json: objects[0]: missing key \"type\"");
}

}  // namespace
