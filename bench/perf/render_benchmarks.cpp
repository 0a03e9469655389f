// render/<scene>/<engine>/<precision>/threads:<n>[/binning:off] and sweep/render/<n>/<engine>/<precision>.
// Engines: kernel (render_into + display, as a host that wants the frame too), kernel_image
// (render_image, the fused path to display bytes), scalar_ref, embree.
#include "benchmarks.hpp"
#include "render_engines.hpp"

#include <lanecast/scenefile/builtin_scenes.hpp>

namespace lanecast::bench {

namespace {

ViewPlane own_view(const BenchScene& s) { return s.view; }

/// The opening scene at 1920×1080: the pixel size is scaled so that the 1080 rows span the
/// original 200-unit window (400 × 0.5); the wider frame shows the same window and more.
ViewPlane full_hd(const BenchScene& s) {
    ViewPlane vp = s.view;
    vp.pixel_size = s.view.pixel_size * s.view.vres / 1080.0;
    vp.hres = 1920, vp.vres = 1080;
    return vp;
}

RenderOptions kernel_options(Precision p, int threads, bool binning) {
    RenderOptions o;
    o.precision = p;
    o.threads = threads;
    o.binning = binning;
    return o;
}

void register_all_engines(const std::string& prefix, const RenderCase& rc) {
    for (const Precision p : {Precision::f32, Precision::f64})
        for (const int threads : {1, 2})
            register_kernel_render(prefix + "/kernel/" + (p == Precision::f32 ? "float" : "double") + "/threads:" +
                                       std::to_string(threads),
                                   rc, kernel_options(p, threads, true));
    register_kernel_render(prefix + "/kernel/float/threads:1/binning:off", rc,
                           kernel_options(Precision::f32, 1, false));
    register_kernel_image_render(prefix + "/kernel_image/float/threads:1", rc, kernel_options(Precision::f32, 1, true));
    register_kernel_image_render(prefix + "/kernel_image/float/threads:2", rc, kernel_options(Precision::f32, 2, true));
    register_kernel_image_render(prefix + "/kernel_image/double/threads:1", rc, kernel_options(Precision::f64, 1, true));
    register_scalar_ref_render(prefix + "/scalar_ref/double/threads:1", rc);
    if (embree_available()) register_embree_render(prefix + "/embree/float/threads:1", rc);
}

}  // namespace

void register_render_benchmarks() {
    for (const std::string& name : scenefile::builtin_scene_names()) {
        const RenderCase rc{name, [name]() -> const BenchScene& { return builtin_scene(name); }, own_view};
        register_all_engines("render/" + name, rc);
    }
    const RenderCase hd{"chapter3-opener@1920x1080",
                        []() -> const BenchScene& { return builtin_scene("chapter3-opener"); }, full_hd};
    register_all_engines("render/" + hd.key, hd);
}

void register_render_sweep() {
    for (const std::size_t n : kSweepCounts) {
        const std::string prefix = "sweep/render/" + std::to_string(n);
        // Same key as render/random-N: the scene and view are the same, so is the reference.
        const RenderCase rc{"random-" + std::to_string(n), [n]() -> const BenchScene& { return random_scene(n); },
                            own_view};
        register_kernel_render(prefix + "/kernel/float", rc, kernel_options(Precision::f32, 1, true));
        register_kernel_image_render(prefix + "/kernel_image/float", rc, kernel_options(Precision::f32, 1, true));
        if (embree_available()) register_embree_render(prefix + "/embree/float", rc);
        register_scalar_ref_render(prefix + "/scalar_ref/double", rc);
    }
}

}  // namespace lanecast::bench
