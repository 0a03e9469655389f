// lanecast::render: validates the view, runs the hit pass, then the tracer turns hits into colours.
#include "render/cull/cull_render.hpp"
#include "render/ortho/ortho_render.hpp"
#include "render/pinhole/pinhole_basis.hpp"
#include "render/pinhole/pinhole_render.hpp"
#include "render/display_map.hpp"
#include "render/tracers.hpp"
#include "common/memory_budget.hpp"
#include "common/thread_team.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>
#include <string>

namespace lanecast {

namespace {

// Frames up to 2^28 pixels (16384²): beyond that, sizes would overflow int arithmetic.
constexpr long long kMaxPixels = 1ll << 28;

// What is wrong with a request, or code none with an empty message when it is valid.
struct Problem {
    ErrorCode code = ErrorCode::none;
    std::string message;
    [[nodiscard]] bool empty() const noexcept { return code == ErrorCode::none; }
};

Problem check_view(const ViewPlane& vp, Precision p) {
    const ErrorCode bad = ErrorCode::invalid_view;
    if (vp.hres <= 0 || vp.vres <= 0) return {bad, "view_plane: hres and vres must be > 0"};
    if (static_cast<long long>(vp.hres) * vp.vres > kMaxPixels)
        return {bad, "view_plane: more than 2^28 pixels (" + std::to_string(vp.hres) + "x" + std::to_string(vp.vres) + ")"};
    if (!std::isfinite(vp.pixel_size) || !(vp.pixel_size > 0)) return {bad, "view_plane: pixel_size must be finite and > 0"};
    if (!std::isfinite(vp.gamma) || !(vp.gamma > 0)) return {bad, "view_plane: gamma must be finite and > 0"};
    if (!std::isfinite(vp.zw)) return {bad, "view_plane: zw must be finite"};
    // Pixel origins reach s·max(hres, vres)/2 and the pixel size itself must be a float: else
    // origins become inf or NaN (rays beyond 1.8e19 merely miss or give the entry root, §6).
    const double reach = std::fmax(std::fabs(vp.zw), vp.pixel_size * std::max(1.0, 0.5 * std::max(vp.hres, vp.vres)));
    if (p == Precision::f32 && reach > double(std::numeric_limits<float>::max()))
        return {ErrorCode::beyond_float_range, "view_plane: pixel origins beyond float's range (render in double)"};
    return {};
}

int thread_count(const RenderOptions& opt) { return opt.threads > 0 ? opt.threads : omp_get_num_procs(); }

// Requests below this size skip reading the limits (a few /proc reads would show in the timing
// of small renders); if their allocation fails all the same, the bad_alloc is caught below.
constexpr std::size_t kCheckAbove = std::size_t(64) << 20;

// Bytes a render allocates (docs/design.md §17): the Frame (id 4 + t 8 + rgb 12 bytes a pixel)
// and/or the image (3), plus the workspace of the hit pass — origins per padded column and row,
// per tile its start and its count per thread, and per sphere the scene's front-to-back copy
// (6 values, kept with the scene), its binning entry and one tile-row entry (6 values and 6
// ints each). Spheres listed in many rows, and the threads' tile-row buffers, need more; that
// allocation is guarded by the catch alone. Culled views need far less (below).
struct Need {
    std::size_t output, workspace;
    [[nodiscard]] std::size_t total() const noexcept { return output + workspace; }
};

Need bytes_needed(const Scene& scene, const ViewPlane& vp, const RenderOptions& opt, RenderOutput out) {
    const std::size_t px = std::size_t(vp.hres) * std::size_t(vp.vres);
    const bool frame = out == RenderOutput::frame || opt.tracer != Tracer::colour;
    const std::size_t output = (frame ? 24 * px : 0) + (out == RenderOutput::image ? 3 * px : 0);
    const std::size_t sz = opt.precision == Precision::f32 ? 4 : 8;
    const std::size_t cols = (std::size_t(vp.hres) + 7) / 8, rows = (std::size_t(vp.vres) + 15) / 16;
    const std::size_t tile = 4 * (std::size_t(thread_count(opt)) + 1);
    const std::size_t workspace = (8 * cols + 16 * rows) * sz + tile * cols * rows + scene.sphere_count() * (18 * sz + 48);
    // The culled pass (render/cull/) keeps per view only the origins, a byte per sphere for the
    // stats, and per thread one region's rays and depths (< 1 MiB).
    if (opt.binning && detail::culls(scene.impl(), vp, opt.camera))
        return {output, (8 * cols + 8 * rows) * sz + (opt.stats != nullptr ? scene.sphere_count() : 0) +
                            (std::size_t(1) << 20) * std::size_t(thread_count(opt))};
    return {output, workspace};
}

std::string mib(std::size_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / double(1 << 20));
    return text;
}

const char* tracer_name(Tracer t) {
    switch (t) {
        case Tracer::colour: return "colour";
        case Tracer::depth: return "depth";
        case Tracer::normal: return "normal";
        case Tracer::id: return "id";
    }
    return "?";
}

// What every render entry checks: a valid view and options, a precision the scene was built
// for, and buffers that fit in the memory available. `message` is empty when admitted.
struct Admission {
    Status status;
    ErrorCode code;
    std::string message;
    std::size_t bytes;
    int threads = 1;  ///< the team the render runs with, when admitted
};

// The team of threads the render can start (common/thread_team.hpp): all cores falls back to
// those that could be started; an explicit count is refused unless all of them could be.
Admission with_team(Admission a, const RenderOptions& opt) {
    const int wanted = thread_count(opt);
    const detail::TeamProbe team = detail::probe_team(wanted);
    a.threads = team.threads;
    if (team.threads == wanted || opt.threads == 0) return a;
    return {Status::out_of_memory, ErrorCode::out_of_memory,
            "render: cannot start " + std::to_string(wanted) + " threads (" + std::to_string(team.threads) +
                " could be started): " + std::strerror(team.error),
            a.bytes};
}

// `opt` with the admitted team.
RenderOptions on_team(const RenderOptions& opt, const Admission& a) {
    RenderOptions o = opt;
    o.threads = a.threads;
    return o;
}

Admission admit(const Scene& scene, const ViewPlane& vp, const RenderOptions& opt, RenderOutput out) {
    if (Problem err = check_view(vp, opt.precision); !err.empty())
        return {Status::invalid_argument, err.code, std::move(err.message), 0};
    if (std::string err = check_threads(opt.threads); !err.empty())
        return {Status::invalid_argument, ErrorCode::invalid_argument, std::move(err), 0};
    if (std::string err = check_camera(opt.camera); !err.empty())
        return {Status::invalid_argument, ErrorCode::invalid_camera, err, 0};
    // A camera check_camera accepts fails check_camera_for only on float's range.
    if (std::string err = detail::check_camera_for(opt.camera, vp, opt.precision == Precision::f32); !err.empty())
        return {Status::invalid_argument, ErrorCode::beyond_float_range, err, 0};
    const Scene::Impl& m = scene.impl();
    if (!(opt.precision == Precision::f32 ? m.has_float : m.has_double))
        return {Status::unsupported_precision, ErrorCode::unsupported_precision,
                std::string("render: ") + to_string(Status::unsupported_precision), 0};
    const Need need = bytes_needed(scene, vp, opt, out);
    if (need.total() <= kCheckAbove) return with_team({Status::ok, ErrorCode::none, {}, need.total()}, opt);
    const detail::MemoryBudget budget = detail::available_memory();
    const std::size_t reserve = budget.reserve(thread_count(opt));
    if (budget.bytes >= reserve && budget.bytes - reserve >= need.total())
        return with_team({Status::ok, ErrorCode::none, {}, need.total()}, opt);
    return {Status::out_of_memory, ErrorCode::out_of_memory,
            "render " + std::to_string(vp.hres) + "x" + std::to_string(vp.vres) + " (" + tracer_name(opt.tracer) +
                " tracer, " + (opt.precision == Precision::f32 ? "float" : "double") + "): needs " + mib(need.total()) +
                " (output " + mib(need.output) + ", workspace " + mib(need.workspace) + ") plus " + mib(reserve) +
                " reserve, but " + mib(budget.bytes) + " is available (" + budget.source + ")",
            need.total()};
}

void hit_pass(const Scene::Impl& m, const ViewPlane& vp, const RenderOptions& opt, const detail::HitTargets& out) {
    if (opt.stats != nullptr) *opt.stats = RenderStats{};
    if (opt.binning && detail::culls(m, vp, opt.camera)) {
        if (opt.precision == Precision::f32)
            detail::render_hits_culled<float>(m, vp, opt, thread_count(opt), out);
        else
            detail::render_hits_culled<double>(m, vp, opt, thread_count(opt), out);
        return;
    }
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

Status render_into(Frame& frame, const Scene& scene, const ViewPlane& vp, const RenderOptions& options) {
    const Scene::Impl& m = scene.impl();
    const Admission a = admit(scene, vp, options, RenderOutput::frame);
    if (a.status != Status::ok) return a.status;
    const RenderOptions opt = on_team(options, a);
    try {
        const std::size_t n = std::size_t(vp.hres) * std::size_t(vp.vres);
        frame.hres = vp.hres, frame.vres = vp.vres;
        frame.id.resize(n), frame.t.resize(n), frame.rgb.resize(n);
        hit_pass(m, vp, opt, {frame.t.data(), frame.id.data(), nullptr, nullptr, opt.stop, opt.progress});
        detail::shade(m, vp, opt.camera, opt.tracer, thread_count(opt), frame);
    } catch (const std::bad_alloc&) {  // no allocation happens inside a parallel region
        return Status::out_of_memory;
    }
    return Status::ok;
}

Status render_image(Image8& image, const Scene& scene, const ViewPlane& vp, const RenderOptions& options, ToneMap tone) {
    const Admission a = admit(scene, vp, options, RenderOutput::image);
    if (a.status != Status::ok) return a.status;
    const RenderOptions opt = on_team(options, a);
    if (opt.tracer != Tracer::colour) {
        Frame frame;
        if (const Status s = render_into(frame, scene, vp, opt); s != Status::ok) return s;
        try {
            image = display(frame, vp.gamma, tone, thread_count(opt));
        } catch (const std::bad_alloc&) {
            return Status::out_of_memory;
        }
        return Status::ok;
    }
    const Scene::Impl& m = scene.impl();
    try {
        // Tone mapping and gamma act on each colour alone: map the palette, not the pixels.
        const bool usual = vp.gamma == 1.0 && tone == ToneMap::max_to_one;
        const std::vector<std::uint8_t> other = usual ? std::vector<std::uint8_t>{} : detail::display_palette(m.palette, vp.gamma, tone);
        const std::vector<std::uint8_t>& palette8 = usual ? m.palette8 : other;
        image.width = vp.hres, image.height = vp.vres;
        image.rgb.resize(std::size_t(vp.hres) * std::size_t(vp.vres) * 3);
        hit_pass(m, vp, opt, {nullptr, nullptr, palette8.data(), image.rgb.data(), opt.stop, opt.progress});
    } catch (const std::bad_alloc&) {
        return Status::out_of_memory;
    }
    return Status::ok;
}

Expected<std::size_t> check_render(const Scene& scene, const ViewPlane& vp, const RenderOptions& opt, RenderOutput out) {
    Admission a = admit(scene, vp, opt, out);
    if (a.status != Status::ok) return Expected<std::size_t>::failure(a.code, std::move(a.message));
    return a.bytes;
}

// A function-try-block: an allocation failure anywhere (the Frame's own vectors included)
// becomes an out_of_memory failure, never an exception at the host.
Expected<Frame> render(const Scene& scene, const ViewPlane& vp, const RenderOptions& opt) try {
    if (Admission a = admit(scene, vp, opt, RenderOutput::frame); a.status != Status::ok)
        return Expected<Frame>::failure(a.code, std::move(a.message));
    Frame frame;
    if (const Status s = render_into(frame, scene, vp, opt); s != Status::ok)
        return Expected<Frame>::failure(s == Status::out_of_memory ? ErrorCode::out_of_memory : ErrorCode::other,
                                        std::string("render: ") + to_string(s));
    return frame;
} catch (const std::bad_alloc&) {
    return Expected<Frame>::failure(ErrorCode::out_of_memory, "render: out of memory");
}

}  // namespace lanecast
