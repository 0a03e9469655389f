// scalar_ref_selftest, render and display cases: Figure 3.18 against an independent
// integer count, an off-centre sphere on an odd-sized, half-scale view plane (row order,
// column count, PNG row order), and the display pipeline (tone map, gamma, truncation).
#include "selftest_check.hpp"

#include <cstdint>
#include <memory>

namespace selftest {
namespace {

using scalar_ref::Quadratic;

/// Machine epsilon of Real (2^-112 for __float128, whose numeric_limits strict modes lack).
template <class Real>
Real unit() {
    if constexpr (std::is_same_v<Real, __float128>) {
        __float128 u = 1;
        for (int i = 0; i < 112; i++) u /= 2;
        return u;
    } else {
        return std::numeric_limits<Real>::epsilon();
    }
}

/// Brute force in integers: pixel (r, c) has x = X/m, y = Y/m with X = 2c − hres + 1,
/// Y = 2r − vres + 1 and m = 2/s; it hits the sphere (cx, cy, ·, R) iff the centre
/// distance² ≤ R² (tangent counts).
bool expect_hit(int r, int c, int hres, int vres, long m, long cx, long cy, long R) {
    const long X = 2L * c - hres + 1 - m * cx;
    const long Y = 2L * r - vres + 1 - m * cy;
    return X * X + Y * Y <= m * m * R * R;
}

/// Checks pixel (r, c) of `out`: id, 8-bit colour at the PNG-order offset, and t against
/// the __float128 value zw − √(R² − dx² − dy²) from the same exact inputs (8 ulp).
template <class Real>
void check_pixel(const scalar_ref::RenderOutput<Real>& out, int r, int c, bool hit, const std::uint8_t hit_rgb[3],
                 const std::uint8_t miss_rgb[3], __float128 x, __float128 y, __float128 R, const std::string& name) {
    const std::size_t i = static_cast<std::size_t>(r) * out.hres + c;
    const std::size_t k = 3 * (static_cast<std::size_t>(out.vres - 1 - r) * out.hres + c);
    const std::uint8_t* want = hit ? hit_rgb : miss_rgb;
    const std::string where = name + " pixel (" + std::to_string(r) + "," + std::to_string(c) + ")";
    check(out.id[i] == (hit ? 0 : -1), where + ": id " + std::to_string(out.id[i]));
    check(out.rgb8[k] == want[0] && out.rgb8[k + 1] == want[1] && out.rgb8[k + 2] == want[2], where + ": rgb8");
    if (!hit) {
        check(!(out.t[i] < scalar_ref::ref_infinity<Real>()), where + ": t of a miss " + str(out.t[i]));
        return;
    }
    const __float128 t_exact = 100 - scalar_ref::ref_sqrt(R * R - x * x - y * y);
    const __float128 err = scalar_ref::ref_fabs(static_cast<__float128>(out.t[i]) - t_exact);
    check(err <= 8 * static_cast<__float128>(unit<Real>()) * t_exact, where + ": t " + str(out.t[i]));
}

template <class Real>
void figure_3_18(Quadratic q, bool single) {
    const std::string name = std::string(type_name<Real>()) + "/" + quad_name(q) + (single ? "/SingleSphere" : "/MultipleObjects") + ": Figure 3.18";
    scalar_ref::World<Real> w;
    w.vp.set_hres(200);
    w.vp.set_vres(200);
    w.vp.set_pixel_size(1.0);
    w.vp.set_gamma(1.0);
    if (single) {
        w.sphere.set_center(Real(0));
        w.sphere.set_radius(Real(85));
        w.set_tracer(std::make_unique<scalar_ref::SingleSphere<Real>>(&w));
    } else {
        w.add_sphere({0, 0, 0}, Real(85), scalar_ref::red);
    }
    w.set_quadratic(q);
    const auto out = w.render_scene();
    // Independent count: odd X, Y in [−199, 199] with (X/2)² + (Y/2)² < 85².
    long want = 0;
    for (long X = -199; X <= 199; X += 2)
        for (long Y = -199; Y <= 199; Y += 2) want += (X * X + Y * Y < 4 * 85 * 85) ? 1 : 0;
    long red = 0;
    for (std::size_t k = 0; k + 2 < out.rgb8.size(); k += 3)
        red += (out.rgb8[k] == 255 && out.rgb8[k + 1] == 0 && out.rgb8[k + 2] == 0) ? 1 : 0;
    check(out.rgb8.size() == 3u * 200 * 200 && red == want,
          name + ": " + std::to_string(red) + " red pixels, want " + std::to_string(want));
    const std::uint8_t on[3] = {255, 0, 0}, off[3] = {0, 0, 0};
    for (int r = 0; r < 200; r++)
        for (int c = 0; c < 200; c++)
            check_pixel(out, r, c, expect_hit(r, c, 200, 200, 2, 0, 0, 85), on, off, (2 * c - 199) / __float128(2),
                        (2 * r - 199) / __float128(2), 85, name);
}

template <class Real>
void off_centre(Quadratic q) {
    const std::string name = std::string(type_name<Real>()) + "/" + quad_name(q) + ": off-centre 201x199 s=0.5";
    scalar_ref::World<Real> w;
    w.vp.set_hres(201);
    w.vp.set_vres(199);
    w.vp.set_pixel_size(0.5);
    w.background_color = scalar_ref::RGBColor(0, 1, 0);
    w.add_sphere({20, -10, 0}, Real(30), scalar_ref::RGBColor(0, 0, 1), q);
    const auto out = w.render_scene();
    check(out.hres == 201 && out.vres == 199 && out.id.size() == 201u * 199 && out.t.size() == out.id.size() &&
              out.color.size() == out.id.size() && out.rgb8.size() == 3 * out.id.size(),
          name + ": output sizes");
    const std::uint8_t on[3] = {0, 0, 255}, off[3] = {0, 255, 0};
    for (int r = 0; r < 199; r++)
        for (int c = 0; c < 201; c++)
            check_pixel(out, r, c, expect_hit(r, c, 201, 199, 4, 20, -10, 30), on, off,
                        (2 * c - 201 + 1) / __float128(4) - 20, (2 * r - 199 + 1) / __float128(4) + 10, 30, name);
}

/// One-pixel render of a plane facing the camera with colour `c`; returns its 8-bit colour.
std::string display(scalar_ref::RGBColor c, scalar_ref::ToneMap tm, double gamma, bool miss = false) {
    scalar_ref::World<double> w;
    w.vp.set_hres(1);
    w.vp.set_vres(1);
    w.vp.set_tone_map(tm);
    w.vp.set_gamma(gamma);
    w.background_color = c;
    if (!miss) w.add_plane({0, 0, 0}, {0, 0, 1}, c);
    const auto out = w.render_scene();
    const bool ok = out.color[0] == c && out.id[0] == (miss ? -1 : 0) && out.t[0] == (miss ? out.t[0] : 100.0);
    return (ok ? "" : "bad record ") + std::to_string(out.rgb8[0]) + "," + std::to_string(out.rgb8[1]) + "," +
           std::to_string(out.rgb8[2]);
}

void display_cases() {
    using scalar_ref::RGBColor;
    using scalar_ref::ToneMap;
    const auto expect = [](const std::string& got, const std::string& want, const std::string& what) {
        check(got == want, "display: " + what + ": got " + got + ", want " + want);
    };
    expect(display(RGBColor(2, 1, 0.5f), ToneMap::max_to_one, 1.0), "255,127,63", "max_to_one (2,1,0.5)");
    expect(display(RGBColor(2, 1, 0.5f), ToneMap::clamp_to_colour, 1.0), "255,0,0", "clamp_to_colour (2,1,0.5)");
    expect(display(RGBColor(0.25f), ToneMap::clamp_to_colour, 1.0), "63,63,63", "in gamut, gamma 1 (truncation)");
    expect(display(RGBColor(0.25f), ToneMap::max_to_one, 2.0), "127,127,127", "gamma 2");
    expect(display(RGBColor(0, 0, 1), ToneMap::max_to_one, 1.0, true), "0,0,255", "background on a miss");
}

}  // namespace

void run_render_cases() {
    for (const Quadratic q : {Quadratic::stable, Quadratic::textbook}) {
        for (const bool single : {true, false}) {
            figure_3_18<float>(q, single);
            figure_3_18<double>(q, single);
            figure_3_18<long double>(q, single);
            figure_3_18<__float128>(q, single);
        }
        off_centre<float>(q);
        off_centre<double>(q);
        off_centre<long double>(q);
        off_centre<__float128>(q);
    }
    display_cases();
}

}  // namespace selftest
