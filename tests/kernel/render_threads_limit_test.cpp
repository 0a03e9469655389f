// A render whose threads cannot be created (docs/design.md §17): under RLIMIT_NPROC = 1, as an
// unprivileged user, an explicit count fails with out_of_memory and a message (libgomp would end
// the process), all cores falls back to the calling thread with the same pixels, and display()
// maps on fewer threads. The library, not the tool: no process but the test's child.
#include "nproc_limit.hpp"
#include <lanecast/lanecast.hpp>

#include <gtest/gtest.h>

namespace lctest {
namespace {

TEST(RenderThreadsLimit, ExplicitCountFailsAndAllCoresFallsBack) {
    auto scene = lanecast::SceneBuilder().add(lanecast::SphereDesc{}).build();
    ASSERT_TRUE(scene.has_value()) << scene.error();
    lanecast::ViewPlane vp;
    vp.hres = vp.vres = 300;  // above display's parallel threshold
    lanecast::RenderOptions one;
    one.threads = 1;
    const auto expected = lanecast::render(*scene, vp, one);
    ASSERT_TRUE(expected.has_value()) << expected.error();
    const std::string result = under_nproc_limit([&]() -> std::string {
        lanecast::RenderOptions two;
        two.threads = 2;
        const auto failed = lanecast::render(*scene, vp, two);
        if (failed) return "threads = 2 rendered";
        if (failed.error() != "render: cannot start 2 threads (1 could be started): Resource temporarily unavailable")
            return "message: " + failed.error();
        if (failed.code() != lanecast::ErrorCode::out_of_memory) return "code: " + std::string(to_string(failed.code()));
        lanecast::Image8 image;
        if (lanecast::render_image(image, *scene, vp, two) != lanecast::Status::out_of_memory) return "render_image rendered";
        lanecast::RenderOptions all;
        all.threads = 0;
        const auto frame = lanecast::render(*scene, vp, all);
        if (!frame) return "threads = 0: " + frame.error();
        if (frame->t != expected->t || frame->id != expected->id) return "threads = 0: other pixels";
        if (lanecast::display(*frame, 1.0, lanecast::ToneMap::max_to_one, 2).rgb !=
            lanecast::display(*expected, 1.0, lanecast::ToneMap::max_to_one, 1).rgb)
            return "display on 2 threads: other bytes";
        return "";
    });
    if (result.starts_with("skip: ")) GTEST_SKIP() << result.substr(6);
    EXPECT_EQ(result, "");
}

}  // namespace
}  // namespace lctest
