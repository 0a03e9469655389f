// render/random-<n>/<view>/<engine>/float/<W>x<H> (issue 20, "views at scale"; docs/design.md
// §10, §13): the scale workload's cloud of n random spheres (scale_scene) through the views of
// scale_views.hpp (orthographic, pinhole-outside, pinhole-inside) at 400x400 and 1920x1080, for
// n = 10^5 and 10^6, and 10^7 only when the environment variable LANECAST_BENCH_HUGE=1 is set
// (that scene, its reference world and its Embree copy take ~4 GB and half a minute to build).
// Engines, one thread, float:
// - kernel: render_into + display, as the pinhole rows' kernel engine;
// - embree: rtcIntersect8 (EmbreeSpheres, coherent) on the same rays in 4×2-pixel packets
//   (view_packets.hpp; making the rays is not timed), the hits written into a Frame, + display.
// Each row is checked once before timing against the scalar reference on sampled pixels
// (view_check.hpp). Kernel rows also report, from one untimed render after the check, the
// RenderStats counters, `owners` (distinct ids in the frame) and, with Embree, `embree_id_diff`:
// pixels whose id differs from Embree's for the same ray — ties and tangents make some of these
// legitimate, so it is a counter, not a check. Scenes are built on first use, once per n.
#include "bench_scenes.hpp"
#include "bench_util.hpp"
#include "benchmarks.hpp"
#include "embree_engine.hpp"
#include "embree_scale.hpp"
#include "frame_timing.hpp"
#include "scale_views.hpp"
#include "view_check.hpp"
#include "view_packets.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lanecast::bench {

namespace {

/// The Embree scene of scale_scene(n), committed on first use. Precondition: embree_available().
const EmbreeSpheres& embree_spheres(std::size_t n) {
    static std::map<std::size_t, std::unique_ptr<EmbreeSpheres>> cache;
    auto& slot = cache[n];
    if (!slot) {
        // The spheres as the float-only scene stores them: the values the kernel answers with.
        const Scene& scene = scale_scene(n).scene;
        std::vector<SphereDesc> spheres(scene.size());
        for (std::size_t id = 0; id < spheres.size(); ++id) spheres[id] = scene.sphere(int(id));
        slot = make_embree_spheres(spheres, float(scene.epsilon()));
    }
    return *slot;
}

/// Embree's answers for one view: the rays are made once; cast() is what the embree row times.
class EmbreeView {
public:
    EmbreeView(std::size_t n, const ViewSetup& v)
        : e_(embree_spheres(n)), scene_(scale_scene(n).scene), v_(v), rays_(view_packets(v.camera, v.plane)),
          hits_(rays_.packets.size()) {}
    /// rtcIntersect8 on every packet (FTZ/DAZ on meanwhile only), then the hits into `f`.
    bool cast(Frame& f) {
        {
            const FlushDenormals ftz_daz;
            e_.intersect8(rays_.packets, hits_, true);
        }
        write_hits(f, v_.plane, rays_, hits_, scene_);
        return true;
    }

private:
    const EmbreeSpheres& e_;
    const Scene& scene_;
    ViewSetup v_;
    ViewPackets rays_;
    std::vector<HitPacket<float>> hits_;
};

/// What a kernel row reports besides its time, measured once on an untimed render.
struct KernelFacts {
    RenderStats stats;
    std::size_t owners = 0;          ///< distinct ids ≥ 0 in the frame
    std::int64_t embree_id_diff = -1;  ///< −1: no Embree in this build
};

std::size_t distinct_ids(const Frame& f, std::size_t objects) {
    std::vector<bool> seen(objects);
    std::size_t count = 0;
    for (const std::int32_t id : f.id)
        if (id >= 0 && !seen[std::size_t(id)]) seen[std::size_t(id)] = true, ++count;
    return count;
}

KernelFacts measure(std::size_t n, const ViewSetup& v, RenderOptions opt) {
    const Scene& scene = scale_scene(n).scene;
    KernelFacts k;
    opt.stats = &k.stats;
    Frame frame;
    if (render_into(frame, scene, v.plane, opt) != Status::ok) return k;
    k.owners = distinct_ids(frame, scene.size());
    if (!embree_available()) return k;
    Frame theirs;
    EmbreeView(n, v).cast(theirs);
    k.embree_id_diff = 0;
    for (std::size_t i = 0; i < frame.id.size(); ++i) k.embree_id_diff += frame.id[i] != theirs.id[i];
    return k;
}

/// measure() once per row, however often Google Benchmark runs it.
const KernelFacts& facts_once(const std::string& name, std::size_t n, const ViewSetup& v, const RenderOptions& opt) {
    static std::map<std::string, KernelFacts> cache;
    auto it = cache.find(name);
    if (it == cache.end()) it = cache.emplace(name, measure(n, v, opt)).first;
    return it->second;
}

void report(benchmark::State& st, const KernelFacts& k) {
    const auto put = [&](const char* key, double value) { st.counters[key] = benchmark::Counter(value); };
    put("nodes_visited", double(k.stats.nodes_visited));
    put("leaves_visited", double(k.stats.leaves_visited));
    put("sphere_tiles", double(k.stats.sphere_tiles));
    put("spheres_tested", double(k.stats.spheres_tested));
    put("owners", double(k.owners));
    if (k.embree_id_diff >= 0) put("embree_id_diff", double(k.embree_id_diff));
}

void kernel_row(const std::string& name, std::size_t n, const ViewSetup& v) {
    add(name, [=](benchmark::State& st) {
        const BenchScene& s = scale_scene(n);
        RenderOptions opt;
        opt.threads = 1, opt.precision = Precision::f32, opt.camera = v.camera;
        auto fill = [&](Frame& f) { return render_into(f, s.scene, v.plane, opt) == Status::ok; };
        Frame frame;
        const std::string& error = check_once(name, [&]() -> std::string {
            if (!fill(frame)) return "render failed";
            return check_view(s, v.plane, v.camera, frame, kernel_tolerance(opt.precision, s.scene.quadratic()));
        });
        if (skip_on_error(st, error)) return;
        const KernelFacts& facts = facts_once(name, n, v, opt);
        time_frames(st, frame, v.plane, opt.threads, fill);
        report(st, facts);
    });
}

void embree_row(const std::string& name, std::size_t n, const ViewSetup& v) {
    add(name, [=](benchmark::State& st) {
        const BenchScene& s = scale_scene(n);
        EmbreeView embree(n, v);
        auto fill = [&](Frame& f) { return embree.cast(f); };
        Frame frame;
        const std::string& error = check_once(name, [&]() -> std::string {
            fill(frame);
            return check_view(s, v.plane, v.camera, frame, Tolerance::embree());
        });
        if (skip_on_error(st, error)) return;
        time_frames(st, frame, v.plane, 1, fill);
    });
}

}  // namespace

void register_view_benchmarks() {
    std::vector<std::size_t> counts{100000, 1000000};
    if (huge_enabled()) counts.push_back(10000000);
    const int sizes[][2] = {{400, 400}, {1920, 1080}};
    for (const std::size_t n : counts)
        for (const ScaleView view : kScaleViews)
            for (const auto& size : sizes) {
                const ViewSetup v = scale_view(view, size[0], size[1]);
                const std::string prefix = "render/random-" + std::to_string(n) + "/" + std::string(view_name(view)) + "/";
                const std::string suffix = "/float/" + std::to_string(size[0]) + "x" + std::to_string(size[1]);
                kernel_row(prefix + "kernel" + suffix, n, v);
                if (embree_available()) embree_row(prefix + "embree" + suffix, n, v);
            }
}

}  // namespace lanecast::bench
