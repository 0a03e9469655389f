// Every tracer's whole image (colour, depth, normal, id), both tone maps, gamma 1 and 2.2,
// float and double, against a reference image computed from scalar_ref (docs/design.md §10): the
// reference's hit per pixel (id, t, ShadeRec normal, MultipleObjects colour) becomes the
// tracer's documented colour (render.hpp) and goes through World::display_pixel. Pixels in an
// ambiguity band are skipped; elsewhere ids are identical, colour and id images identical, and
// depth and normal colours within kLinear of the reference (the kernel's t and normal carry
// rounding the reference does not); their bytes may differ by 1 where (int)(255 c) truncates
// across an integer.
#include "render_support.hpp"
#include "sanitized.hpp"
#include "tally.hpp"

#include <lanecast/scenefile/builtin_scenes.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace lctest {
namespace {

using lanecast::Tracer;

// The id tracer's colour (render.hpp: "a colour per id"): hue (id + 1)·φ⁻¹ mod 1, full
// saturation and value, so that neighbouring ids get distant hues.
lanecast::Color id_colour(int id) {
    const double h = std::fmod(0.61803398874989484 * (id + 1), 1.0) * 6;
    const int sector = int(h);
    const auto f = float(h - sector);
    const lanecast::Color table[6] = {{1, f, 0}, {1 - f, 1, 0}, {0, 1, f}, {0, 1 - f, 1}, {f, 0, 1}, {1, 0, 1 - f}};
    return table[std::min(sector, 5)];
}

struct Case {
    std::string name;
    lanecast::Scene scene;
    lanecast::ViewPlane vp;
};

std::vector<Case> cases(lanecast::Quadratic q) {
    std::vector<Case> out;
    for (const char* name : {"fig3-20-two-spheres-plane", "chapter3-opener"}) {
        auto desc = lanecast::scenefile::load_builtin(name);
        EXPECT_TRUE(desc.has_value()) << desc.error();
        auto scene = lanecast::scenefile::build_scene(*desc, lanecast::Precisions::both, q);
        EXPECT_TRUE(scene.has_value()) << scene.error();
        out.push_back({name, std::move(scene).value(), sanitized_view(desc->view)});
    }
    // Out-of-gamut colours (components up to 3) so that both tone maps act.
    Rng rng(test_seed());
    lanecast::ViewPlane vp;
    vp.hres = 61, vp.vres = 47;
    RenderScene rs = random_render_scene(rng, "61x47 60 bright spheres + 1 plane", vp, 60, 1);
    for (ObjectDesc& o : rs.objects)
        if (o.is_sphere) o.sphere.color = {3 * o.sphere.color.r, o.sphere.color.g, 2 * o.sphere.color.b};
    out.push_back({rs.name, builder_for(rs.objects, {lanecast::Isa::best, q}).build().value(), vp});
    return out;
}

constexpr double kLinearFloat = 1e-3, kLinearDouble = 1e-9;

template <class T>
void check_images(const Case& c, lanecast::Quadratic q) {
    const Oracle<T> oracle(c.scene, q);
    const scalar_ref::World<double>& w = oracle.wide();
    const auto n = std::size_t(c.vp.hres) * std::size_t(c.vp.vres);
    std::vector<scalar_ref::ShadeRec<double>> ref(n, scalar_ref::ShadeRec<double>(w));
    std::vector<scalar_ref::RGBColor> colour(n);
    std::vector<bool> skip(n);
    double tmin = INFINITY, tmax = -INFINITY;
    const T s = T(c.vp.pixel_size);
    for (int r = 0; r < c.vp.vres; ++r)
        for (int col = 0; col < c.vp.hres; ++col) {
            const std::size_t i = std::size_t(r) * std::size_t(c.vp.hres) + std::size_t(col);
            const lanecast::Ray<T> ray{s * T((col + 0.5) - 0.5 * c.vp.hres), s * T((r + 0.5) - 0.5 * c.vp.vres),
                                       T(c.vp.zw), 0, 0, -1};
            const scalar_ref::Ray<double> rd({double(ray.ox), double(ray.oy), double(ray.oz)}, {0, 0, -1});
            colour[i] = w.tracer_ptr->trace_ray(rd, ref[i]);
            skip[i] = oracle.ambiguous(ray);
            if (ref[i].object_id >= 0) tmin = std::min(tmin, ref[i].t), tmax = std::max(tmax, ref[i].t);
        }
    const double span = tmax > tmin ? tmax - tmin : 1;
    const double linear = sizeof(T) == sizeof(float) ? kLinearFloat : kLinearDouble;
    for (const Tracer tracer : {Tracer::colour, Tracer::depth, Tracer::normal, Tracer::id}) {
        const char* tname = tracer == Tracer::colour ? "colour" : tracer == Tracer::depth ? "depth"
                          : tracer == Tracer::normal ? "normal" : "id";
        const bool continuous = tracer == Tracer::depth || tracer == Tracer::normal;
        lanecast::RenderOptions opt{sizeof(T) == sizeof(float) ? lanecast::Precision::f32 : lanecast::Precision::f64,
                                    tracer};
        const lanecast::Frame f = render_or_fail(c.scene, c.vp, opt);
        ASSERT_EQ(f.id.size(), n);
        std::vector<scalar_ref::RGBColor> want(n);
        long bad = 0;
        double worst = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const auto& sr = ref[i];
            auto map = [](double v) { return float(std::clamp(0.5 * (v + 1), 0.0, 1.0)); };
            if (sr.object_id < 0) want[i] = colour[i];  // the background
            else if (tracer == Tracer::colour) want[i] = colour[i];
            else if (tracer == Tracer::depth) want[i] = scalar_ref::RGBColor(float(1 - 0.9 * (sr.t - tmin) / span));
            else if (tracer == Tracer::normal) want[i] = {map(sr.normal.x), map(sr.normal.y), map(sr.normal.z)};
            else { const lanecast::Color k = id_colour(sr.object_id); want[i] = {k.r, k.g, k.b}; }
            if (skip[i]) continue;
            const lanecast::Color g = f.rgb[i];
            const double d = std::max({std::fabs(g.r - want[i].r), std::fabs(g.g - want[i].g), std::fabs(g.b - want[i].b)});
            worst = std::max(worst, d);
            if ((f.id[i] != sr.object_id || d > (continuous ? linear : 0.0)) && ++bad <= 5)
                ADD_FAILURE() << c.name << " " << tname << " pixel " << i << ": id " << f.id[i] << " rgb (" << g.r << ", "
                              << g.g << ", " << g.b << ") vs reference id " << sr.object_id << " rgb (" << want[i].r << ", "
                              << want[i].g << ", " << want[i].b << ")";
        }
        EXPECT_EQ(bad, 0) << c.name << " " << tname;
        std::printf("[measured] %s %s %s: largest colour difference %.3g\n", c.name.c_str(), precision_name<T>(), tname, worst);
        for (const auto tone : {lanecast::ToneMap::max_to_one, lanecast::ToneMap::clamp_to_colour})
            for (const double gamma : {1.0, 2.2}) {
                scalar_ref::World<double> display_world;
                display_world.vp.hres = c.vp.hres, display_world.vp.vres = c.vp.vres;
                display_world.vp.set_gamma(gamma);
                display_world.vp.set_tone_map(tone == lanecast::ToneMap::max_to_one ? scalar_ref::ToneMap::max_to_one
                                                                                     : scalar_ref::ToneMap::clamp_to_colour);
                scalar_ref::RenderOutput<double> out;
                out.hres = c.vp.hres, out.vres = c.vp.vres;
                out.rgb8.assign(3 * n, 0);
                for (int r = 0; r < c.vp.vres; ++r)
                    for (int col = 0; col < c.vp.hres; ++col)
                        display_world.display_pixel(r, col, want[std::size_t(r) * std::size_t(c.vp.hres) + std::size_t(col)], out);
                const lanecast::Image8 shown = lanecast::display(f, gamma, tone);
                lanecast::Image8 fused;
                lanecast::ViewPlane vp = c.vp;
                vp.gamma = gamma;
                ASSERT_EQ(lanecast::render_image(fused, c.scene, vp, opt, tone), lanecast::Status::ok);
                EXPECT_EQ(fused.rgb, shown.rgb) << c.name << " " << tname << ": render_image vs display(render)";
                long wrong = 0;
                for (int r = 0; r < c.vp.vres; ++r)
                    for (int col = 0; col < c.vp.hres; ++col) {
                        const std::size_t i = std::size_t(r) * std::size_t(c.vp.hres) + std::size_t(col);
                        if (skip[i]) continue;
                        const std::size_t k = out.rgb8_offset(r, col);
                        for (std::size_t ch = 0; ch < 3; ++ch) {
                            const int diff = std::abs(int(shown.rgb[k + ch]) - int(out.rgb8[k + ch]));
                            if (diff > (continuous ? 1 : 0) && ++wrong <= 3)
                                ADD_FAILURE() << c.name << " " << tname << " gamma " << gamma << " pixel (" << r << ", "
                                              << col << ") byte " << int(shown.rgb[k + ch]) << " vs " << int(out.rgb8[k + ch]);
                        }
                    }
                EXPECT_EQ(wrong, 0) << c.name << " " << tname << " gamma " << gamma;
            }
    }
}

TEST(RenderTracerOracle, EveryTracerToneMapAndGammaMatchesScalarRefImage) {
    for (const auto q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook})
        for (const Case& c : cases(q)) {
            SCOPED_TRACE(c.name + " " + name(q) + " seed " + std::to_string(test_seed()));
            check_images<float>(c, q);
            check_images<double>(c, q);
        }
}

}  // namespace
}  // namespace lctest
