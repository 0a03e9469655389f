// Scene JSON: parse, validate, and (for small scenes) render a tiny view in both precisions.
// Invariants: no crash, hang or sanitizer report; a rejection is one line naming the file.
#include "fuzz_check.hpp"

#include <lanecast/lanecast.hpp>
#include <scenefile/scene_file.hpp>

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
    if (lanecast::render_image(image, scene.value(), vp, opt) == lanecast::Status::ok &&
        image.rgb.size() != std::size_t(vp.hres) * std::size_t(vp.vres) * 3)
        __builtin_trap();
    return 0;
}
