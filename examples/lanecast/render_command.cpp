#include "choices.hpp"
#include "commands.hpp"

#include <lanecast/render.hpp>
#include <scenefile/atomic_file.hpp>
#include <scenefile/png_writer.hpp>
#include <scenefile/rays_csv.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <optional>

namespace lanecast::cli {
namespace {

/// Largest --hres/--vres: PNG allows 2^31 − 1, but libpng refuses more than 10^6 by default.
constexpr int kMaxResolution = 1000000;

/// Accepts a finite number > 0 (CLI::PositiveNumber lets NaN through).
CLI::Validator positive_finite() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            const bool ok = !text.empty() && *end == '\0' && std::isfinite(v) && v > 0;
            return ok ? std::string() : "Value " + text + " is not a finite number > 0";
        },
        "POSITIVE");
}

/// The best wall time of repeated renders, scene to display bytes (at most 20 runs or ~0.3 s):
/// a first render also pays for thread start-up and first-touch page faults.
struct Timing {
    double best;
    int runs;
};

Timing time_renders(const Scene& scene, const ViewPlane& view, const RenderOptions& options, ToneMap tone) {
    Image8 image;
    Timing t{1e300, 0};
    double total = 0;
    while (t.runs < 20 && total < 0.3) {
        const auto start = std::chrono::steady_clock::now();
        (void)render_image(image, scene, view, options, tone);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        t.best = std::min(t.best, s), total += s, ++t.runs;
    }
    return t;
}

class RenderCommand final : public Command {
public:
    explicit RenderCommand(CLI::App& app)
        : Command(app.add_subcommand("render", "render a scene through its view plane to a PNG")) {
        CLI::App& cmd = subcommand();
        add_scene_options(cmd, scene_, false);
        cmd.add_option("-o,--output", output_, "PNG file (default: <scene name>.png)");
        cmd.add_option("--tracer", tracer_, "colour, depth, normal or id")
            ->check(CLI::IsMember(tracer_names()))->capture_default_str();
        cmd.add_option("--tone", tone_, "tone mapping: max-to-one or clamp")
            ->check(CLI::IsMember(tone_names()))->capture_default_str();
        cmd.add_option("--threads", threads_, "worker threads (0 = all cores)")
            ->check(CLI::Range(0, 4096))->capture_default_str();
        cmd.add_option("--hres", hres_, "override the view plane's columns")->check(CLI::Range(1, kMaxResolution));
        cmd.add_option("--vres", vres_, "override the view plane's rows")->check(CLI::Range(1, kMaxResolution));
        cmd.add_option("--pixel-size", pixel_size_, "override the pixel size")->check(positive_finite());
        cmd.add_option("--hits", hits_, "also write id,t per pixel (bottom row first) to this CSV file");
        cmd.add_flag("--no-binning", no_binning_, "test every sphere for every packet (same answers, slower)");
    }

    int run() const override {
        const auto loaded = load_and_build(scene_);
        if (!loaded) return fail(loaded.error());
        const scenefile::SceneDescription& desc = loaded->description;
        ViewPlane view = desc.view;
        if (hres_ > 0) view.hres = hres_;
        if (vres_ > 0) view.vres = vres_;
        if (pixel_size_ > 0) view.pixel_size = pixel_size_;
        const std::string png_path = output_.empty() ? desc.name + ".png" : output_;

        // Create every output first: an unwritable directory fails before any work, and
        // no file is replaced unless all of them were written completely.
        auto png = scenefile::AtomicFile::create(png_path);
        if (!png) return fail(png.error());
        std::optional<scenefile::AtomicFile> hits;
        if (!hits_.empty()) {
            auto file = scenefile::AtomicFile::create(hits_);
            if (!file) return fail(file.error());
            hits.emplace(std::move(file).value());
        }

        RenderOptions options;
        options.precision = to_precision(scene_.precision);
        options.tracer = to_tracer(tracer_);
        options.threads = threads_;
        options.binning = !no_binning_;
        // The picture: straight to display bytes, unless per-pixel hits are wanted too.
        Image8 image;
        std::optional<Frame> frame;
        if (hits) {
            auto rendered = render(loaded->scene, view, options);
            if (!rendered) return fail(desc.origin + ": render: " + rendered.error());
            image = display(*rendered, view.gamma, to_tone(tone_));
            frame.emplace(std::move(rendered).value());
        } else if (const Status st = render_image(image, loaded->scene, view, options, to_tone(tone_)); st != Status::ok) {
            return fail(desc.origin + ": render: " + to_string(st));
        }
        const Timing timing = time_renders(loaded->scene, view, options, to_tone(tone_));

        if (auto err = scenefile::write_png(png->stream(), image, png_path)) return fail(*err);
        if (hits) {
            const std::string text = scenefile::format_hits(frame->id, frame->t);
            if (std::fwrite(text.data(), 1, text.size(), hits->stream()) != text.size())
                return fail(hits_ + ": cannot write file");
            if (auto err = hits->commit()) return fail(*err);
        }
        if (auto err = png.value().commit()) return fail(*err);

        const double rays = double(view.hres) * double(view.vres);
        std::printf("%s: %dx%d, %s, %.0f rays in %.3f ms (best of %d renders), %.1f Mrays/s -> %s\n",
                    desc.name.c_str(), view.hres, view.vres, scene_.precision.c_str(), rays, timing.best * 1e3,
                    timing.runs, rays / timing.best * 1e-6, png_path.c_str());
        return 0;
    }

private:
    SceneOptions scene_;
    std::string output_;
    std::string tracer_ = "colour";
    std::string tone_ = "max-to-one";
    int threads_ = 0;
    int hres_ = 0;
    int vres_ = 0;
    double pixel_size_ = 0;
    std::string hits_;
    bool no_binning_ = false;
};

}  // namespace

std::unique_ptr<Command> add_render_command(CLI::App& app) { return std::make_unique<RenderCommand>(app); }

}  // namespace lanecast::cli
