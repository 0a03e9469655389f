// render/<scene>/pinhole/<engine>/<precision>/threads:<n>[/binning:off] (docs/design.md §13):
// the cameras of pinhole_cameras.hpp. Engines: kernel (render_into + display), kernel_image
// (render_image), scalar_ref (World<double> with its Pinhole camera), embree (rtcIntersect8 on
// the same pinhole rays, 4×2-pixel packets, + display). Every engine except scalar_ref is
// checked once against the reference's pinhole hits before timing.
#include "benchmarks.hpp"
#include "bench_scenes.hpp"
#include "bench_util.hpp"
#include "embree_engine.hpp"
#include "frame_timing.hpp"
#include "pinhole_cameras.hpp"
#include "reference_render.hpp"
#include "view_check.hpp"
#include "view_packets.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lanecast::bench {

namespace {

struct PinholeCase {
    std::string scene;
    PinholeCamera cam;
};

RenderOptions options(const PinholeCamera& cam, Precision p, int threads, bool binning) {
    RenderOptions o;
    o.precision = p, o.threads = threads, o.binning = binning;
    o.camera = {Projection::pinhole, cam};
    return o;
}

void register_kernel(const std::string& name, const PinholeCase& pc, const RenderOptions& opt, bool image_only) {
    benchmark::internal::Benchmark* b = add(name, [=](benchmark::State& st) {
        const BenchScene& s = builtin_scene(pc.scene);
        const ViewPlane vp = s.view;
        Frame frame;
        Image8 image;
        const std::string& error = check_once(name, [&]() -> std::string {
            if (render_into(frame, s.scene, vp, opt) != Status::ok || render_image(image, s.scene, vp, opt) != Status::ok)
                return "render failed";
            if (image.rgb != display(frame, vp.gamma).rgb) return "render_image differs from display(render_into(...))";
            return check_pinhole(s, vp, pc.cam, frame, kernel_tolerance(opt.precision, s.scene.quadratic()));
        });
        if (skip_on_error(st, error)) return;
        if (!image_only) {
            time_frames(st, frame, vp, opt.threads, [&](Frame& f) { return render_into(f, s.scene, vp, opt) == Status::ok; });
            return;
        }
        for (auto _ : st) {
            benchmark::DoNotOptimize(render_image(image, s.scene, vp, opt));
            benchmark::DoNotOptimize(image.rgb.data());
            benchmark::ClobberMemory();
        }
        set_rate_counters(st, pixels(vp));
    });
    if (opt.threads != 1) b->UseRealTime();
}

void register_scalar_ref(const std::string& name, const PinholeCase& pc) {
    add(name, [=](benchmark::State& st) {
        const BenchScene& s = builtin_scene(pc.scene);
        const double tests = pixels(s.view) * double(std::max<std::size_t>(1, s.scene.size()));
        const int factor = std::max(1, int(std::ceil(std::sqrt(tests / kMaxReferenceTests))));
        const ViewPlane vp = reduced(s.view, factor);
        if (factor > 1) st.SetLabel("reduced to " + std::to_string(vp.hres) + "x" + std::to_string(vp.vres) + " over the same window");
        scalar_ref::World<double>& w = *s.world;
        w.vp = to_reference(vp);
        w.set_camera(std::make_unique<scalar_ref::Pinhole<double>>(reference_camera(pc.cam)));
        for (auto _ : st) {
            const auto out = w.render_scene();
            benchmark::DoNotOptimize(out.rgb8.data());
            benchmark::ClobberMemory();
        }
        w.set_camera(nullptr);  // the other benchmarks render this world orthographically
        set_rate_counters(st, pixels(vp));
    });
}

void register_embree(const std::string& name, const PinholeCase& pc) {
    add(name, [=](benchmark::State& st) {
        const BenchScene& s = builtin_scene(pc.scene);
        const EmbreeEngine& e = embree_of(s);
        const ViewPlane vp = s.view;
        const ViewPackets rays = view_packets({Projection::pinhole, pc.cam}, vp);  // not timed: favours Embree
        std::vector<HitPacket<float>> hits(rays.packets.size());
        auto fill = [&](Frame& f) {
            {
                const FlushDenormals ftz_daz;
                e.intersect(rays.packets, hits, true);
            }
            write_hits(f, vp, rays, hits, s.scene);
            return true;
        };
        Frame frame;
        const std::string& error = check_once(name, [&]() -> std::string {
            fill(frame);
            return check_pinhole(s, vp, pc.cam, frame, Tolerance::embree());
        });
        if (skip_on_error(st, error)) return;
        time_frames(st, frame, vp, 1, fill);
    });
}

}  // namespace

void register_pinhole_benchmarks() {
    const PinholeCase cases[] = {{"chapter3-opener", kOpenerPinhole}, {"random-100000", kRandomPinhole}};
    for (const PinholeCase& pc : cases) {
        const std::string prefix = "render/" + pc.scene + "/pinhole/";
        for (const Precision p : {Precision::f32, Precision::f64})
            for (const int threads : {1, 2})
                register_kernel(prefix + "kernel/" + (p == Precision::f32 ? "float" : "double") + "/threads:" + std::to_string(threads),
                                pc, options(pc.cam, p, threads, true), false);
        register_kernel(prefix + "kernel/float/threads:1/binning:off", pc, options(pc.cam, Precision::f32, 1, false), false);
        register_kernel(prefix + "kernel_image/float/threads:1", pc, options(pc.cam, Precision::f32, 1, true), true);
        register_scalar_ref(prefix + "scalar_ref/double/threads:1", pc);
        if (embree_available()) register_embree(prefix + "embree/float/threads:1", pc);
    }
}

}  // namespace lanecast::bench
