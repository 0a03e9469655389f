// Every failure the library returns carries the ErrorCode a host branches on (docs/design.md
// §15): one named case per code and failure site, exact expectations. Out-of-memory cases run
// in a child process whose address space is capped just above what it already uses.
#include "sanitized.hpp"

#include <lanecast/lanecast.hpp>

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>
#include <string>

namespace {

using lanecast::ErrorCode;
using lctest::kSanitized;
using lanecast::PlaneDesc;
using lanecast::Precisions;
using lanecast::SceneBuilder;
using lanecast::SphereDesc;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Sanitizers (kSanitized, sanitized.hpp) reserve terabytes of address space up front and abort
// rather than fail an allocation, so an address-space cap says nothing about the library under them.

void expect_code(const lanecast::Expected<lanecast::Scene>& scene, ErrorCode want, const std::string& message) {
    ASSERT_FALSE(scene.has_value()) << "expected " << lanecast::to_string(want);
    EXPECT_EQ(scene.code(), want) << "got " << lanecast::to_string(scene.code()) << ": " << scene.error();
    EXPECT_NE(scene.error().find(message), std::string::npos) << scene.error();
}

TEST(ErrorCodes, SuccessHasCodeNoneAndAnEmptyMessage) {
    const auto scene = SceneBuilder().add(SphereDesc{}).build();
    ASSERT_TRUE(scene.has_value());
    EXPECT_EQ(scene.code(), ErrorCode::none);
    EXPECT_EQ(scene.error(), "");
}

TEST(ErrorCodes, EveryCodeHasItsOwnName) {
    std::set<std::string> names;
    for (int c = int(ErrorCode::none); c <= int(ErrorCode::other); ++c) names.insert(lanecast::to_string(ErrorCode(c)));
    EXPECT_EQ(names.size(), std::size_t(int(ErrorCode::other) + 1));
    EXPECT_EQ(names.count("unknown"), 0u);
    EXPECT_STREQ(lanecast::to_string(ErrorCode::beyond_float_range), "beyond_float_range");
}

TEST(ErrorCodes, InvalidObjectForEveryField) {
    const std::vector<std::pair<SceneBuilder, std::string>> cases = {
        {SceneBuilder().add(SphereDesc{{kNaN, 0, 0}, 1}), "object 0 (sphere): center"},
        {SceneBuilder().add(SphereDesc{{0, 0, 0}, 0.0}), "object 0 (sphere): radius"},
        {SceneBuilder().add(SphereDesc{{0, 0, 0}, kInf}), "object 0 (sphere): radius"},
        {SceneBuilder().add(SphereDesc{{0, 0, 0}, 1, {-1, 0, 0}}), "object 0 (sphere): color"},
        {SceneBuilder().add(SphereDesc{}).add(PlaneDesc{{0, kInf, 0}}), "object 1 (plane): point"},
        {SceneBuilder().add(SphereDesc{}).add(PlaneDesc{{0, 0, 0}, {0, 0, 0}}), "object 1 (plane): normal"},
        {SceneBuilder().add(SphereDesc{}).add(PlaneDesc{{0, 0, 0}, {0, 1, 0}, {0, float(kNaN), 0}}), "object 1 (plane): color"},
    };
    for (const auto& [b, message] : cases) {
        SCOPED_TRACE(message);
        expect_code(b.build(), ErrorCode::invalid_object, message);
        expect_code(b.build(Precisions::double_only), ErrorCode::invalid_object, message);
    }
}

TEST(ErrorCodes, BeyondFloatRangeOnlyWhenFloatIsAskedFor) {
    for (const SceneBuilder& b : {SceneBuilder().add(SphereDesc{{2e19, 0, 0}, 1}),
                                  SceneBuilder().add(PlaneDesc{{0, 0, -3e19}, {0, 0, 1}})}) {
        expect_code(b.build(), ErrorCode::beyond_float_range, "overflows float");
        expect_code(b.build(Precisions::float_only), ErrorCode::beyond_float_range, "overflows float");
        EXPECT_TRUE(b.build(Precisions::double_only).has_value());
    }
}

TEST(ErrorCodes, InvalidArgumentForBuilderSettings) {
    expect_code(SceneBuilder().epsilon(kNaN).build(), ErrorCode::invalid_argument, "epsilon");
    expect_code(SceneBuilder().epsilon(-1).build(), ErrorCode::invalid_argument, "epsilon");
    expect_code(SceneBuilder().background({0, -0.5f, 0}).build(), ErrorCode::invalid_argument, "background");
}

TEST(ErrorCodes, UnsupportedIsaFromTheEnvironment) {
    const char* old = std::getenv("LANECAST_ISA");
    const std::string saved = old ? old : "";
    setenv("LANECAST_ISA", "avx9000", 1);
    const auto scene = SceneBuilder().add(SphereDesc{}).build();
    if (old) setenv("LANECAST_ISA", saved.c_str(), 1); else unsetenv("LANECAST_ISA");
    expect_code(scene, ErrorCode::unsupported_isa, "LANECAST_ISA");
}

TEST(ErrorCodes, UnsupportedIsaForcedOnACpuWithoutIt) {
    const auto have = lanecast::supported_isas();
    for (const lanecast::Isa isa : {lanecast::Isa::sse4_2, lanecast::Isa::avx2, lanecast::Isa::avx512})
        if (std::find(have.begin(), have.end(), isa) == have.end())
            return expect_code(SceneBuilder().isa(isa).build(), ErrorCode::unsupported_isa, lanecast::to_string(isa));
    GTEST_SKIP() << "this build and CPU run every ISA";
}

lanecast::Scene small_scene(Precisions p = Precisions::both) {
    return SceneBuilder().add(SphereDesc{{0, 0, 0}, 50}).build(p).value();
}

TEST(ErrorCodes, RenderCodes) {
    const lanecast::Scene scene = small_scene();
    lanecast::ViewPlane vp;
    vp.hres = 0;
    EXPECT_EQ(lanecast::render(scene, vp).code(), ErrorCode::invalid_view);
    vp = {}, vp.gamma = kNaN;
    EXPECT_EQ(lanecast::render(scene, vp).code(), ErrorCode::invalid_view);
    vp = {}, vp.zw = 1e39;  // beyond float's range: refused in float, rendered in double
    EXPECT_EQ(lanecast::render(scene, vp).code(), ErrorCode::beyond_float_range);
    EXPECT_TRUE(lanecast::render(scene, vp, {lanecast::Precision::f64}).has_value());
    lanecast::RenderOptions opt;
    opt.threads = -1;
    EXPECT_EQ(lanecast::render(scene, {}, opt).code(), ErrorCode::invalid_argument);
    EXPECT_EQ(lanecast::render(small_scene(Precisions::double_only), {}).code(), ErrorCode::unsupported_precision);
    EXPECT_EQ(lanecast::render(small_scene(Precisions::float_only), {}, {lanecast::Precision::f64}).code(),
              ErrorCode::unsupported_precision);
}

TEST(ErrorCodesDeathTest, ValueOnAFailureAbortsWithTheCodeAndMessage) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const auto bad = SceneBuilder().add(SphereDesc{{0, 0, 0}, -1}).build();
    EXPECT_DEATH((void)bad.value(), "Expected::value\\(\\) called on a failure \\(invalid_object\\): object 0 \\(sphere\\): radius");
    EXPECT_DEATH((void)bad->size(), "called on a failure \\(invalid_object\\)");
}

// Caps the address space at what the process maps now plus `extra` bytes.
void cap_address_space(std::size_t extra) {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    unsigned long pages = 0;
    if (f == nullptr || std::fscanf(f, "%lu", &pages) != 1) std::_Exit(90);
    std::fclose(f);
    const rlim_t limit = rlim_t(pages) * 4096 + extra;
    const rlimit r{limit, limit};
    if (setrlimit(RLIMIT_AS, &r) != 0) std::_Exit(91);
}

TEST(ErrorCodesDeathTest, OutOfMemoryDuringBuild) {
    if (kSanitized) GTEST_SKIP() << "address-space caps do not apply under a sanitizer";
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            SceneBuilder b;
            for (int i = 0; i < 400000; ++i) b.add(SphereDesc{{double(i), 0, 0}, 0.5});  // ~48 MB of descriptions
            cap_address_space(16u << 20);
            const auto scene = b.build();
            std::fprintf(stderr, "%s: %s\n", lanecast::to_string(scene.code()), scene.error().c_str());
            std::_Exit(int(scene.code()));
        },
        ::testing::ExitedWithCode(int(ErrorCode::out_of_memory)), "out_of_memory: scene: out of memory");
}

TEST(ErrorCodes, ReserveBeyondMemoryIsAHintNotTaken) {
    SceneBuilder b;
    EXPECT_NO_THROW(b.reserve(std::numeric_limits<std::size_t>::max()));  // beyond max_size: length_error inside
    // 2^50 objects: bad_alloc inside. ASan aborts on a request beyond its allocator's maximum
    // instead of throwing, so that half runs only unsanitized.
    if (!kSanitized) {
        EXPECT_NO_THROW(b.reserve(std::size_t(1) << 50));
    }
    const auto scene = b.add(SphereDesc{{0, 0, 0}, 1}).build();
    ASSERT_TRUE(scene) << scene.error();
    EXPECT_EQ(scene->size(), 1u);
}

TEST(ErrorCodesDeathTest, OutOfMemoryWhileAdding) {
    if (kSanitized) GTEST_SKIP() << "address-space caps do not apply under a sanitizer";
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            SceneBuilder b;
            cap_address_space(16u << 20);
            for (int i = 0; i < 400000; ++i) b.add(SphereDesc{{double(i), 0, 0}, 0.5});  // ~48 MB: add fails, quietly
            const auto scene = b.build();
            std::fprintf(stderr, "%s: %s\n", lanecast::to_string(scene.code()), scene.error().c_str());
            std::_Exit(int(scene.code()));
        },
        ::testing::ExitedWithCode(int(ErrorCode::out_of_memory)), "out_of_memory: scene: out of memory while adding");
}

TEST(ErrorCodesDeathTest, OutOfMemoryDuringRender) {
    if (kSanitized) GTEST_SKIP() << "address-space caps do not apply under a sanitizer";
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            const lanecast::Scene scene = small_scene();
            lanecast::ViewPlane vp;
            vp.hres = vp.vres = 16384;  // 2^28 pixels: a 6 GB Frame, 800 MB of display bytes
            cap_address_space(64u << 20);
            lanecast::Frame frame;
            lanecast::Image8 image;
            const bool into = lanecast::render_into(frame, scene, vp) == lanecast::Status::out_of_memory;
            const bool bytes = lanecast::render_image(image, scene, vp) == lanecast::Status::out_of_memory;
            const auto whole = lanecast::render(scene, vp);
            std::fprintf(stderr, "into %d image %d render %s\n", into, bytes, lanecast::to_string(whole.code()));
            std::_Exit(into && bytes ? int(whole.code()) : 100);
        },
        ::testing::ExitedWithCode(int(ErrorCode::out_of_memory)), "into 1 image 1 render out_of_memory");
}

}  // namespace
