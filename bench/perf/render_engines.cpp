#include "render_engines.hpp"

#include "bench_util.hpp"
#include "embree_engine.hpp"
#include "frame_timing.hpp"
#include "reference_render.hpp"

#include <algorithm>
#include <cmath>

namespace lanecast::bench {

namespace {

Tolerance tolerance(const BenchScene& s, Precision p) { return kernel_tolerance(p, s.scene.quadratic()); }

/// Checks `fill` once against the reference, then times fill + display (on `threads`, as the
/// render's own option).
template <class Fill>
void run_frame_engine(benchmark::State& st, const std::string& name, const RenderCase& rc, const Tolerance& tol,
                      int threads, Fill&& fill) {
    const BenchScene& s = rc.scene();
    const ViewPlane vp = rc.view(s);
    Frame frame;
    const std::string& error = check_once(name, [&]() -> std::string {
        if (!fill(frame)) return "render failed";
        return check_frame(s, vp, cached_reference(rc.key, s, vp), frame, display(frame, vp.gamma), tol);
    });
    if (skip_on_error(st, error)) return;
    time_frames(st, frame, vp, threads, fill);
}

}  // namespace

void register_kernel_render(const std::string& name, const RenderCase& rc, const RenderOptions& opt) {
    benchmark::internal::Benchmark* b = add(name, [=](benchmark::State& st) {
        const Scene& scene = rc.scene().scene;
        const ViewPlane vp = rc.view(rc.scene());
        run_frame_engine(st, name, rc, tolerance(rc.scene(), opt.precision), opt.threads,
                         [&](Frame& f) { return render_into(f, scene, vp, opt) == Status::ok; });
    });
    if (opt.threads != 1) b->UseRealTime();
}

void register_kernel_image_render(const std::string& name, const RenderCase& rc, const RenderOptions& opt) {
    benchmark::internal::Benchmark* b = add(name, [=](benchmark::State& st) {
        const BenchScene& s = rc.scene();
        const ViewPlane vp = rc.view(s);
        Image8 image;
        const std::string& error = check_once(name, [&]() -> std::string {
            Frame frame;
            if (render_into(frame, s.scene, vp, opt) != Status::ok || render_image(image, s.scene, vp, opt) != Status::ok)
                return "render failed";
            const Image8 shown = display(frame, vp.gamma);
            const std::string e = check_frame(s, vp, cached_reference(rc.key, s, vp), frame, shown,
                                              tolerance(s, opt.precision));
            if (!e.empty() || image.rgb == shown.rgb) return e;
            return "render_image differs from display(render_into(...))";
        });
        if (skip_on_error(st, error)) return;
        for (auto _ : st) {
            const Status ok = render_image(image, s.scene, vp, opt);
            benchmark::DoNotOptimize(ok);
            benchmark::DoNotOptimize(image.rgb.data());
            benchmark::ClobberMemory();
        }
        set_rate_counters(st, pixels(vp));
    });
    if (opt.threads != 1) b->UseRealTime();
}

void register_scalar_ref_render(const std::string& name, const RenderCase& rc) {
    add(name, [=](benchmark::State& st) {
        const BenchScene& s = rc.scene();
        const ViewPlane full = rc.view(s);
        const double tests = pixels(full) * double(std::max<std::size_t>(1, s.scene.size()));
        const int factor = std::max(1, int(std::ceil(std::sqrt(tests / kMaxReferenceTests))));
        const ViewPlane vp = reduced(full, factor);
        if (factor > 1)
            st.SetLabel("reduced to " + std::to_string(vp.hres) + "x" + std::to_string(vp.vres) + " over the same window");
        scalar_ref::World<double>& w = *s.world;
        w.vp = to_reference(vp);
        for (auto _ : st) {
            const auto out = w.render_scene();
            benchmark::DoNotOptimize(out.rgb8.data());
            benchmark::ClobberMemory();
        }
        set_rate_counters(st, pixels(vp));
    });
}

void register_embree_render(const std::string& name, const RenderCase& rc) {
    add(name, [=](benchmark::State& st) {
        const EmbreeEngine& e = embree_of(rc.scene());
        const ViewPlane vp = rc.view(rc.scene());
        run_frame_engine(st, name, rc, Tolerance::embree(), 1, [&](Frame& f) {
            const FlushDenormals ftz_daz;  // only while Embree runs: display and the check run without
            e.render_into(f, vp);
            return true;
        });
    });
}

}  // namespace lanecast::bench
