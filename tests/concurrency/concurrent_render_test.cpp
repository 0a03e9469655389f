// Renders from several host threads at once, each with OpenMP workers of its own, and the
// per-thread workspace reused across calls of different sizes and scenes: every frame equals
// the one rendered alone on a fresh thread (docs/design.md §17).
#include "concurrency_support.hpp"

#include <lanecast/render.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <thread>

namespace {

using namespace lanecast;
using namespace lanecast::concurrency;

constexpr std::uint64_t kRenderSeed = 0x5eedf4a3;

/// One render request of a sequence.
struct Job {
    const Scene* scene;
    ViewPlane view;
    RenderOptions options;
};

/// Frame and image of one job, both entry points.
struct Output {
    Frame frame;
    Image8 image;
    int status = -1;
};

std::vector<Output> render_all(const std::vector<Job>& jobs) {
    std::vector<Output> out(jobs.size());
    Frame reused;  // render_into keeps this frame's buffers from one job to the next
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        const Job& job = jobs[j];
        const Status a = render_into(reused, *job.scene, job.view, job.options);
        const Status b = render_image(out[j].image, *job.scene, job.view, job.options);
        out[j].frame = reused;
        out[j].status = a == Status::ok && b == Status::ok ? 0 : int(a == Status::ok ? b : a);
    }
    return out;
}

/// Each job rendered alone, single-threaded, on a new thread (so with an empty workspace).
std::vector<Output> render_fresh(const std::vector<Job>& jobs) {
    std::vector<Output> out;
    for (Job job : jobs) {
        job.options.threads = 1;
        std::thread([&] { out.push_back(render_all({job})[0]); }).join();
    }
    return out;
}

::testing::AssertionResult same_output(const Output& e, const Output& a) {
    if (a.status != 0 || e.status != 0) return ::testing::AssertionFailure() << "status " << a.status << " / " << e.status;
    const Frame &fe = e.frame, &fa = a.frame;
    if (fe.hres != fa.hres || fe.vres != fa.vres || fe.t.size() != fa.t.size())
        return ::testing::AssertionFailure() << "frame size " << fa.hres << "x" << fa.vres;
    for (std::size_t i = 0; i < fe.t.size(); ++i)
        if (std::memcmp(&fe.t[i], &fa.t[i], sizeof(double)) != 0 || fe.id[i] != fa.id[i] ||
            std::memcmp(&fe.rgb[i], &fa.rgb[i], sizeof(Color)) != 0)
            return ::testing::AssertionFailure() << "pixel " << i << ": id " << fa.id[i] << " t " << fa.t[i]
                                                 << ", alone: id " << fe.id[i] << " t " << fe.t[i];
    if (e.image.rgb != a.image.rgb) return ::testing::AssertionFailure() << "image bytes differ";
    return ::testing::AssertionSuccess();
}

ViewPlane view(int hres, int vres, double s) {
    ViewPlane v;
    v.hres = hres, v.vres = vres, v.pixel_size = s, v.zw = 60;
    return v;
}

/// Two host threads' sequences: growing, shrinking and regrowing views, both precisions, two
/// scenes of different sizes (the workspace's per-sphere arrays change length), all tracers.
struct Sequences {
    Scene small = random_builder(kRenderSeed, 40).build().value();
    Scene large = random_builder(kRenderSeed + 1, 400).build().value();
    Scene textbook = random_builder(kRenderSeed + 2, 60).quadratic(Quadratic::textbook).build().value();
    std::vector<Job> of(int host) const {
        const Tracer tracers[] = {Tracer::colour, Tracer::depth, Tracer::normal, Tracer::id};
        std::vector<Job> jobs;
        const ViewPlane views[] = {view(64, 48, 0.9), view(203, 157, 0.3), view(37, 211, 0.25), view(64, 48, 0.9)};
        int k = 0;
        for (const ViewPlane& v : views)
            for (const Scene* s : {&small, &large, &textbook}) {
                RenderOptions o;
                o.threads = 3;
                o.precision = (k + host) % 2 == 0 ? Precision::f32 : Precision::f64;
                o.tracer = tracers[(k + host) % 4];
                o.binning = k % 5 != 4;
                jobs.push_back({s, v, o});
                ++k;
            }
        return jobs;
    }
};

TEST(ConcurrentRender, TwoHostThreadsWithThreeWorkersEach) {
    const Sequences seq;
    const std::vector<Job> jobs[2] = {seq.of(0), seq.of(1)};
    const std::vector<Output> expected[2] = {render_fresh(jobs[0]), render_fresh(jobs[1])};
    std::vector<Output> actual[2];
    run_together(2, [&](int h) { actual[h] = render_all(jobs[h]); });
    for (int h = 0; h < 2; ++h)
        for (std::size_t j = 0; j < jobs[h].size(); ++j)
            EXPECT_TRUE(same_output(expected[h][j], actual[h][j])) << "seed " << kRenderSeed << ", host " << h << ", job " << j;
}

TEST(ConcurrentRender, WorkspaceReusedAcrossCallsOnOneThread) {
    const Sequences seq;
    const std::vector<Job> jobs = seq.of(0);
    const std::vector<Output> expected = render_fresh(jobs);
    const std::vector<Output> actual = render_all(jobs);  // this thread's workspace, every size in turn
    for (std::size_t j = 0; j < jobs.size(); ++j)
        EXPECT_TRUE(same_output(expected[j], actual[j])) << "seed " << kRenderSeed << ", job " << j;
}

// Scenes above the 4096 spheres from which the binning's per-sphere passes run on the render's
// threads (bins.cpp, pinhole_bins.cpp: chunked counting sorts, tile rows filled by the thread
// that renders them), orthographic and pinhole, from two host threads with three workers each.
TEST(ConcurrentRender, ChunkedBinningOrthographicAndPinhole) {
    const Scene scene = random_builder(kRenderSeed + 3, 6000).build().value();
    std::vector<Job> jobs[2];
    for (int host = 0; host < 2; ++host)
        for (int k = 0; k < 4; ++k) {
            RenderOptions o;
            o.threads = 3;
            o.precision = (k + host) % 2 == 0 ? Precision::f32 : Precision::f64;
            if (k >= 2) {
                o.camera.projection = Projection::pinhole;
                o.camera.pinhole = PinholeCamera{{4, 3, 45}, {0, 0, 0}, {0, 1, 0}, 30, 1};
            }
            jobs[host].push_back({&scene, view(64 + 9 * k, 48, 0.7), o});
        }
    const std::vector<Output> expected[2] = {render_fresh(jobs[0]), render_fresh(jobs[1])};
    for (const std::vector<Output>& host : expected)
        for (const Output& o : host) EXPECT_GT(std::count_if(o.frame.id.begin(), o.frame.id.end(), [](int id) { return id >= 0; }), 1000);
    std::vector<Output> actual[2];
    run_together(2, [&](int h) { actual[h] = render_all(jobs[h]); });
    for (int h = 0; h < 2; ++h)
        for (std::size_t j = 0; j < jobs[h].size(); ++j)
            EXPECT_TRUE(same_output(expected[h][j], actual[h][j])) << "seed " << kRenderSeed + 3 << ", host " << h << ", job " << j;
}

}  // namespace
