// lanecast::render: validates the view, runs the hit pass, then the tracer turns hits into colours.
#include "ortho_render.hpp"
#include "pinhole_basis.hpp"
#include "pinhole_render.hpp"
#include "display_map.hpp"
#include "tracers.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace lanecast {

namespace {

// Frames up to 2^28 pixels (16384²): beyond that, sizes would overflow int arithmetic.
constexpr long long kMaxPixels = 1ll << 28;

std::string check_view(const ViewPlane& vp, Precision p) {
    if (vp.hres <= 0 || vp.vres <= 0) return "view_plane: hres and vres must be > 0";
    if (static_cast<long long>(vp.hres) * vp.vres > kMaxPixels) return "view_plane: more than 2^28 pixels";
    if (!std::isfinite(vp.pixel_size) || !(vp.pixel_size > 0)) return "view_plane: pixel_size must be finite and > 0";
    if (!std::isfinite(vp.gamma) || !(vp.gamma > 0)) return "view_plane: gamma must be finite and > 0";
    if (!std::isfinite(vp.zw)) return "view_plane: zw must be finite";
    // Pixel origins reach s·max(hres, vres)/2 and the pixel size itself must be a float: else
    // origins become inf or NaN (rays beyond 1.8e19 merely miss or give the entry root, §6).
    const double reach = std::fmax(std::fabs(vp.zw), vp.pixel_size * std::max(1.0, 0.5 * std::max(vp.hres, vp.vres)));
    if (p == Precision::f32 && reach > double(std::numeric_limits<float>::max()))
        return "view_plane: pixel origins beyond float's range (render in double)";
    return "";
}

// What every render entry checks: a valid view and options, a precision the scene was built for.
Status admit(const Scene::Impl& m, const ViewPlane& vp, const RenderOptions& opt) {
    if (!check_view(vp, opt.precision).empty() || opt.threads < 0) return Status::invalid_argument;
    if (!detail::check_camera_for(opt.camera, vp, opt.precision == Precision::f32).empty()) return Status::invalid_argument;
    const bool built = opt.precision == Precision::f32 ? m.has_float : m.has_double;
    return built ? Status::ok : Status::unsupported_precision;
}

int thread_count(const RenderOptions& opt) { return opt.threads > 0 ? opt.threads : omp_get_num_procs(); }

void hit_pass(const Scene::Impl& m, const ViewPlane& vp, const RenderOptions& opt, const detail::HitTargets& out) {
    if (opt.camera.projection == Projection::pinhole) {
        if (opt.precision == Precision::f32)
            detail::render_hits_pinhole<float>(m, vp, opt, thread_count(opt), out);
        else
            detail::render_hits_pinhole<double>(m, vp, opt, thread_count(opt), out);
        return;
    }
    if (opt.precision == Precision::f32)
        detail::render_hits<float>(m, vp, opt, thread_count(opt), out);
    else
        detail::render_hits<double>(m, vp, opt, thread_count(opt), out);
}

}  // namespace

Status render_into(Frame& frame, const Scene& scene, const ViewPlane& vp, const RenderOptions& opt) {
    const Scene::Impl& m = scene.impl();
    if (const Status s = admit(m, vp, opt); s != Status::ok) return s;
    const std::size_t n = std::size_t(vp.hres) * std::size_t(vp.vres);
    frame.hres = vp.hres, frame.vres = vp.vres;
    frame.id.resize(n), frame.t.resize(n), frame.rgb.resize(n);
    hit_pass(m, vp, opt, {frame.t.data(), frame.id.data(), nullptr, nullptr});
    detail::shade(m, vp, opt.camera, opt.tracer, thread_count(opt), frame);
    return Status::ok;
}

Status render_image(Image8& image, const Scene& scene, const ViewPlane& vp, const RenderOptions& opt, ToneMap tone) {
    if (opt.tracer != Tracer::colour) {
        Frame frame;
        if (const Status s = render_into(frame, scene, vp, opt); s != Status::ok) return s;
        image = display(frame, vp.gamma, tone);
        return Status::ok;
    }
    const Scene::Impl& m = scene.impl();
    if (const Status s = admit(m, vp, opt); s != Status::ok) return s;
    // Tone mapping and gamma act on each colour alone: map the palette, not the pixels.
    const bool usual = vp.gamma == 1.0 && tone == ToneMap::max_to_one;
    const std::vector<std::uint8_t> other = usual ? std::vector<std::uint8_t>{} : detail::display_palette(m.palette, vp.gamma, tone);
    const std::vector<std::uint8_t>& palette8 = usual ? m.palette8 : other;
    image.width = vp.hres, image.height = vp.vres;
    image.rgb.resize(std::size_t(vp.hres) * std::size_t(vp.vres) * 3);
    hit_pass(m, vp, opt, {nullptr, nullptr, palette8.data(), image.rgb.data()});
    return Status::ok;
}

Expected<Frame> render(const Scene& scene, const ViewPlane& vp, const RenderOptions& opt) {
    if (const std::string err = check_view(vp, opt.precision); !err.empty()) return Expected<Frame>::failure(err);
    if (opt.threads < 0) return Expected<Frame>::failure("threads: must be >= 0");
    if (const std::string err = detail::check_camera_for(opt.camera, vp, opt.precision == Precision::f32); !err.empty())
        return Expected<Frame>::failure(err);
    Frame frame;
    if (const Status s = render_into(frame, scene, vp, opt); s != Status::ok)
        return Expected<Frame>::failure(std::string("render: ") + to_string(s));
    return frame;
}

}  // namespace lanecast
