#include "reference_render.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace lanecast::bench {

namespace {

/// Pixel (r, c)'s ray as World::render_scene casts it (eq. 3.10, in double).
scalar_ref::Ray<double> pixel_ray(const ViewPlane& vp, std::size_t index) {
    const int r = int(index / std::size_t(vp.hres)), c = int(index % std::size_t(vp.hres));
    const double s = vp.pixel_size;
    const double x = s * ((double(c) - double(vp.hres) / 2.0) + 0.5);
    const double y = s * ((double(r) - double(vp.vres) / 2.0) + 0.5);
    return {{x, y, vp.zw}, {0, 0, -1}};
}

}  // namespace

std::size_t reference_stride(const ViewPlane& vp, std::size_t objects) {
    const double tests = double(vp.hres) * double(vp.vres) * double(std::max<std::size_t>(1, objects));
    return std::size_t(std::max(1.0, std::ceil(tests / kMaxReferenceTests)));
}

ReferenceFrame reference_frame(const BenchScene& s, const ViewPlane& vp, std::size_t stride) {
    scalar_ref::World<double>& w = *s.world;
    w.vp = to_reference(vp);
    const std::size_t pixels = std::size_t(vp.hres) * std::size_t(vp.vres);
    const auto n = std::ptrdiff_t((pixels + stride - 1) / stride);
    ReferenceFrame f;
    f.pixels.resize(std::size_t(n));
    f.hits.resize(std::size_t(n));
    f.rgb.resize(std::size_t(n));
    // Read-only use of the world per pixel (trace_ray, display_pixel into a per-pixel output).
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        scalar_ref::RenderOutput<double> one;  // a 1 × 1 output: display_pixel's bytes land at offset 0
        one.hres = one.vres = 1;
        one.rgb8.assign(3, 0);
        const auto k = std::size_t(i);
        const auto ray = pixel_ray(vp, k * stride);
        scalar_ref::ShadeRec<double> sr(w);
        const scalar_ref::RGBColor colour = w.tracer_ptr->trace_ray(ray, sr);
        w.display_pixel(0, 0, colour, one);
        f.pixels[k] = k * stride;
        f.hits[k] = {sr.object_id, sr.t};
        f.rgb[k] = {one.rgb8[0], one.rgb8[1], one.rgb8[2]};
    }
    return f;
}

const ReferenceFrame& cached_reference(const std::string& key, const BenchScene& s, const ViewPlane& vp) {
    static std::map<std::string, ReferenceFrame> cache;
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, reference_frame(s, vp)).first;
    return it->second;
}

std::string check_frame(const BenchScene& s, const ViewPlane& vp, const ReferenceFrame& ref, const Frame& frame,
                        const Image8& image, const Tolerance& tol) {
    std::string first;
    std::size_t failures = 0;
    for (std::size_t k = 0; k < ref.pixels.size(); ++k) {
        const std::size_t i = ref.pixels[k];
        const std::size_t r = i / std::size_t(vp.hres), c = i % std::size_t(vp.hres);
        std::string why = check_hit(*s.world, pixel_ray(vp, i), ref.hits[k], frame.id[i], frame.t[i], tol);
        if (why.empty() && frame.id[i] == ref.hits[k].id) {
            const std::size_t at = 3 * ((std::size_t(vp.vres) - 1 - r) * std::size_t(vp.hres) + c);
            if (!std::equal(ref.rgb[k].begin(), ref.rgb[k].end(), image.rgb.begin() + std::ptrdiff_t(at)))
                why = "displayed colour differs";
        }
        if (why.empty()) continue;
        if (failures++ == 0) first = "pixel (row " + std::to_string(r) + ", column " + std::to_string(c) + "): " + why;
    }
    if (failures == 0) return {};
    return first + " (" + std::to_string(failures) + " of " + std::to_string(ref.pixels.size()) +
           " pixels fail)";
}

}  // namespace lanecast::bench
