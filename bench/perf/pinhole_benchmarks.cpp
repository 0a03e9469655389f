// render/<scene>/pinhole/<engine>/<precision>/threads:<n>[/binning:off] (docs/design.md §13):
// the cameras of pinhole_cameras.hpp. Engines: kernel (render_into + display), kernel_image
// (render_image), scalar_ref (World<double> with its Pinhole camera), embree (rtcIntersect8 on
// the same pinhole rays, 4×2-pixel packets, + display). Every engine except scalar_ref is
// checked once against the reference's pinhole hits before timing.
#include "benchmarks.hpp"
#include "bench_scenes.hpp"
#include "bench_util.hpp"
#include "embree_engine.hpp"
#include "pinhole_cameras.hpp"
#include "reference_check.hpp"

#include <scalar_ref/pinhole.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace lanecast::bench {

namespace {

constexpr double kMaxReferenceTests = 1e8;  // as render_engines.cpp: about a second of reference

struct PinholeCase {
    std::string scene;
    PinholeCamera cam;
};

double pixels(const ViewPlane& vp) { return double(vp.hres) * double(vp.vres); }

scalar_ref::Pinhole<double> reference_camera(const PinholeCamera& c) {
    scalar_ref::Pinhole<double> p;
    p.set_eye({c.eye.x, c.eye.y, c.eye.z});
    p.set_lookat({c.look_at.x, c.look_at.y, c.look_at.z});
    p.set_up_vector({c.up.x, c.up.y, c.up.z});
    p.set_view_distance(c.distance);
    p.set_zoom(c.zoom);
    p.compute_uvw();
    return p;
}

// Every k-th pixel (k keeping the reference within kMaxReferenceTests) against the reference's
// ray through the same pixel: check_hit's tolerance and ambiguity bands (reference_check.hpp).
std::string check_pinhole(const BenchScene& s, const ViewPlane& vp, const PinholeCamera& c, const Frame& f,
                          const Tolerance& tol) {
    const scalar_ref::Pinhole<double> cam = reference_camera(c);
    const std::size_t n = std::size_t(vp.hres) * std::size_t(vp.vres);
    const double tests = double(n) * double(std::max<std::size_t>(1, s.scene.size()));
    const auto stride = std::size_t(std::max(1.0, std::ceil(tests / kMaxReferenceTests)));
    const double px = vp.pixel_size / c.zoom;
    std::size_t failures = 0, checked = 0;
    std::string first;
    for (std::size_t i = 0; i < n; i += stride, ++checked) {
        const int r = int(i / std::size_t(vp.hres)), col = int(i % std::size_t(vp.hres));
        const double x = px * ((double(col) - double(vp.hres) / 2) + 0.5), y = px * ((double(r) - double(vp.vres) / 2) + 0.5);
        const scalar_ref::Ray<double> ray(cam.get_eye(), cam.ray_direction(x, y));
        const std::string why = check_hit(*s.world, ray, reference_hit(*s.world, ray), f.id[i], f.t[i], tol);
        if (!why.empty() && failures++ == 0) first = "pixel " + std::to_string(i) + ": " + why;
    }
    if (failures == 0) return {};
    return first + " (" + std::to_string(failures) + " of " + std::to_string(checked) + " sampled pixels fail)";
}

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
        for (auto _ : st) {
            if (image_only) {
                benchmark::DoNotOptimize(render_image(image, s.scene, vp, opt));
                benchmark::DoNotOptimize(image.rgb.data());
            } else {
                benchmark::DoNotOptimize(render_into(frame, s.scene, vp, opt));
                const Image8 shown = display(frame, vp.gamma, ToneMap::max_to_one, opt.threads);
                benchmark::DoNotOptimize(shown.rgb.data());
            }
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

// The pinhole rays of `vp` in 4×2-pixel packets (packet k: rows 2·(k / kx) + l / 4, columns
// 4·(k % kx) + l % 4); lanes beyond the frame repeat pixel (0, 0) and are not written back.
std::vector<RayPacket<float>> embree_packets(const PinholeCamera& cam, const ViewPlane& vp, int& kx) {
    kx = (vp.hres + 3) / 4;
    const int ky = (vp.vres + 1) / 2;
    std::vector<RayPacket<float>> packets(std::size_t(kx) * std::size_t(ky));
    for (int k = 0; k < kx * ky; ++k)
        for (int l = 0; l < 8; ++l) {
            int r = 2 * (k / kx) + l / 4, c = 4 * (k % kx) + l % 4;
            if (r >= vp.vres || c >= vp.hres) r = 0, c = 0;
            const Ray<float> ray = pinhole_ray<float>(cam, vp, r, c);
            RayPacket<float>& p = packets[std::size_t(k)];
            p.ox[l] = ray.ox, p.oy[l] = ray.oy, p.oz[l] = ray.oz, p.dx[l] = ray.dx, p.dy[l] = ray.dy, p.dz[l] = ray.dz;
        }
    return packets;
}

void register_embree(const std::string& name, const PinholeCase& pc) {
    add(name, [=](benchmark::State& st) {
        const BenchScene& s = builtin_scene(pc.scene);
        const EmbreeEngine& e = embree_of(s);
        const ViewPlane vp = s.view;
        int kx = 0;
        const std::vector<RayPacket<float>> packets = embree_packets(pc.cam, vp, kx);  // not timed: favours Embree
        std::vector<HitPacket<float>> hits(packets.size());
        Frame f;
        f.hres = vp.hres, f.vres = vp.vres;
        const std::size_t n = std::size_t(vp.hres) * std::size_t(vp.vres);
        f.id.resize(n), f.t.resize(n), f.rgb.resize(n);
        auto run = [&] {
            {
                const FlushDenormals ftz_daz;
                e.intersect(packets, hits, true);
            }
            for (std::size_t k = 0; k < packets.size(); ++k)
                for (int l = 0; l < 8; ++l) {
                    const int r = 2 * int(k / std::size_t(kx)) + l / 4, c = 4 * int(k % std::size_t(kx)) + l % 4;
                    if (r >= vp.vres || c >= vp.hres) continue;
                    const std::size_t i = std::size_t(r) * std::size_t(vp.hres) + std::size_t(c);
                    f.id[i] = hits[k].id[l], f.t[i] = hits[k].t[l];
                    f.rgb[i] = f.id[i] < 0 ? s.scene.background() : s.scene.color(f.id[i]);
                }
        };
        const std::string& error = check_once(name, [&]() -> std::string {
            run();
            return check_pinhole(s, vp, pc.cam, f, Tolerance::embree());
        });
        if (skip_on_error(st, error)) return;
        for (auto _ : st) {
            run();
            const Image8 shown = display(f, vp.gamma);
            benchmark::DoNotOptimize(shown.rgb.data());
            benchmark::ClobberMemory();
        }
        set_rate_counters(st, pixels(vp));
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
