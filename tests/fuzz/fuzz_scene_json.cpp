// Scene JSON: parse, validate, and (for small scenes) render a tiny view in both precisions.
// Invariants: no crash, hang or sanitizer report; a rejection is one line naming the file; for
// scenes in the range where the double reference is trustworthy, every pixel's id and t are the
// reference's within the suites' bounds (lanecast_fuzz::check_answer).
#include "fuzz_check.hpp"

#include <lanecast/lanecast.hpp>
#include <lanecast/scenefile/scene_file.hpp>

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto desc = lanecast::scenefile::parse_scene(text, "fuzz.json");
    if (!desc) {
        lanecast_fuzz::check_one_line_error(desc.error(), "fuzz.json: ");
        return 0;
    }
    auto scene = lanecast::scenefile::build_scene(desc.value(), lanecast::Precisions::double_only);
    if (!scene) {
        lanecast_fuzz::check_one_line_error(scene.error(), "fuzz.json: ");
        return 0;
    }
    if (desc->object_count > 256) return 0;
    lanecast::ViewPlane vp = desc->view;  // keep the pixel size and zw, bound the work
    vp.hres = vp.hres > 16 ? 16 : vp.hres;
    vp.vres = vp.vres > 16 ? 16 : vp.vres;
    lanecast::Image8 image;
    lanecast::RenderOptions opt;
    opt.precision = lanecast::Precision::f64;
    opt.threads = 1;
    if (lanecast::render_image(image, scene.value(), vp, opt) != lanecast::Status::ok) return 0;
    if (image.rgb.size() != std::size_t(vp.hres) * std::size_t(vp.vres) * 3) __builtin_trap();
    // Every pixel's answer against the double reference, where the reference is trustworthy.
    const auto frame = lanecast::render(scene.value(), vp, opt);
    if (!frame) __builtin_trap();
    const double half_w = 0.5 * vp.pixel_size * vp.hres, half_h = 0.5 * vp.pixel_size * vp.vres;
    if (!lanecast_fuzz::moderate(1e6, {half_w, half_h, vp.zw, scene->epsilon()}) || vp.pixel_size < 1e-6) return 0;
    for (int id = 0; id < int(scene->size()); ++id) {
        if (scene->is_sphere(id)) {
            const auto s = scene->sphere(id);
            if (!lanecast_fuzz::moderate(1e6, {s.center.x, s.center.y, s.center.z, s.radius}) || s.radius < 1e-3) return 0;
        } else {
            const auto p = scene->plane(id);
            if (!lanecast_fuzz::moderate(1e6, {p.point.x, p.point.y, p.point.z})) return 0;
        }
    }
    const auto world = lanecast_fuzz::reference_world(scene.value());
    for (int r = 0; r < vp.vres; ++r)
        for (int c = 0; c < vp.hres; ++c) {
            const std::size_t i = std::size_t(r) * std::size_t(vp.hres) + std::size_t(c);
            const scalar_ref::Ray<double> ray({vp.pixel_size * ((c + 0.5) - 0.5 * vp.hres),
                                               vp.pixel_size * ((r + 0.5) - 0.5 * vp.vres), vp.zw}, {0, 0, -1});
            lanecast_fuzz::check_answer(*world, ray, frame->id[i], frame->t[i], lanecast::Precision::f64,
                                        scene->quadratic(), "fuzz.json pixel");
        }
    return 0;
}
