#include "bench_scenes.hpp"

#include "scale_workload.hpp"

#include <lanecast/scenefile/builtin_scenes.hpp>
#include <lanecast/scenefile/random_scene.hpp>

#include <cstdio>
#include <cstdlib>
#include <map>

namespace lanecast::bench {

namespace {

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "lanecast_bench: %s\n", message.c_str());
    std::exit(2);
}

std::unique_ptr<scalar_ref::World<double>> make_world(const Scene& scene) {
    auto w = std::make_unique<scalar_ref::World<double>>();
    w->set_epsilon(scene.epsilon());
    const Color bg = scene.background();
    w->background_color = scalar_ref::RGBColor(bg.r, bg.g, bg.b);
    for (int id = 0; id < static_cast<int>(scene.size()); ++id) {
        const Color c = scene.color(id);
        const scalar_ref::RGBColor colour(c.r, c.g, c.b);
        if (scene.is_sphere(id)) {
            const SphereDesc s = scene.sphere(id);
            w->add_sphere({s.center.x, s.center.y, s.center.z}, s.radius, colour);
        } else {
            const PlaneDesc p = scene.plane(id);  // normal already normalized by the kernel
            w->add_plane({p.point.x, p.point.y, p.point.z}, {p.normal.x, p.normal.y, p.normal.z}, colour);
        }
    }
    return w;
}

}  // namespace

std::unique_ptr<BenchScene> make_bench_scene(const scenefile::SceneDescription& desc) {
    auto built = scenefile::build_scene(desc);
    if (!built) fail(built.error());
    return make_bench_scene(desc.name, desc.view, std::move(built).value());
}

std::unique_ptr<BenchScene> make_bench_scene(std::string name, const ViewPlane& view, Scene scene) {
    auto b = std::unique_ptr<BenchScene>(new BenchScene{std::move(name), view, std::move(scene), nullptr, nullptr});
    b->world = make_world(b->scene);
    return b;
}

const BenchScene& builtin_scene(const std::string& name) {
    // load_builtin's "random-N" is make_random_scene(N, N): share random_scene's copy.
    if (name.starts_with("random-")) return random_scene(std::stoul(name.substr(7)));
    static std::map<std::string, std::unique_ptr<BenchScene>> cache;
    auto& slot = cache[name];
    if (!slot) {
        const auto desc = scenefile::load_builtin(name);
        if (!desc) fail(desc.error());
        slot = make_bench_scene(*desc);
    }
    return *slot;
}

const BenchScene& random_scene(std::size_t count) {
    static std::map<std::size_t, std::unique_ptr<BenchScene>> cache;
    auto& slot = cache[count];
    if (!slot) slot = make_bench_scene(scenefile::make_random_scene(count, count));
    return *slot;
}

const BenchScene& scale_scene(std::size_t n) {
    static std::map<std::size_t, std::unique_ptr<BenchScene>> cache;
    auto& slot = cache[n];
    if (!slot) {
        auto built = scale_builder(scale_spheres(n), Accel::automatic).build(Precisions::float_only);
        if (!built) fail("scale scene of " + std::to_string(n) + " spheres: " + built.error());
        slot = make_bench_scene("random-" + std::to_string(n), ViewPlane{}, std::move(built).value());
    }
    return *slot;
}

const EmbreeEngine& embree_of(const BenchScene& s) {
    if (!s.embree) s.embree = make_embree(s.scene);
    return *s.embree;
}

scalar_ref::ViewPlane to_reference(const ViewPlane& vp) {
    scalar_ref::ViewPlane r;
    r.set_hres(vp.hres);
    r.set_vres(vp.vres);
    r.set_pixel_size(vp.pixel_size);
    r.set_gamma(vp.gamma);
    r.set_zw(vp.zw);
    return r;
}

ViewPlane reduced(const ViewPlane& vp, int factor) {
    ViewPlane r = vp;
    r.hres = (vp.hres + factor - 1) / factor;
    r.vres = (vp.vres + factor - 1) / factor;
    r.pixel_size = vp.pixel_size * factor;
    return r;
}

}  // namespace lanecast::bench
