// `lanecast render` (docs/design.md §11, §13, §15).
#include "camera_options.hpp"
#include "choices.hpp"
#include "commands.hpp"
#include "formats.hpp"
#include "render_hits.hpp"
#include "render_progress.hpp"
#include "render_view.hpp"

#include <lanecast/render.hpp>
#include <lanecast/scenefile/output.hpp>
#include <lanecast/scenefile/png_writer.hpp>
#include <lanecast/scenefile/same_file.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <new>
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

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class RenderCommand final : public Command {
public:
    explicit RenderCommand(CLI::App& app)
        : Command(app.add_subcommand("render", "render a scene through its camera to a PNG")) {
        CLI::App& cmd = subcommand();
        add_scene_options(cmd, scene_, false);
        cmd.add_option("-o,--output", output_, "PNG file, - = standard output (default: <scene name>.png)");
        cmd.add_option("--tracer", tracer_, "colour, depth, normal or id")
            ->check(CLI::IsMember(tracer_names()))->capture_default_str();
        cmd.add_option("--tone", tone_, "tone mapping: max-to-one or clamp")
            ->check(CLI::IsMember(tone_names()))->capture_default_str();
        add_threads_option(cmd, threads_);
        cmd.add_option("--hres", view_.hres, "override the view plane's columns")->check(CLI::Range(1, kMaxResolution));
        cmd.add_option("--vres", view_.vres, "override the view plane's rows")->check(CLI::Range(1, kMaxResolution));
        cmd.add_option("--pixel-size", view_.pixel_size, "override the pixel size")->check(positive_finite());
        camera_.add_to(cmd);
        cmd.add_option("--hits", hits_, "also write id,t per pixel (bottom row first) to this file (- = stdout)");
        hits_format_ = cmd.add_option("--hits-format", hits_format_name_,
                                      "csv or npy: (vres, hres) records (default: npy for --hits *.npy, else csv)")
                           ->check(CLI::IsMember({"csv", "npy"}));
        cmd.add_option("--repeat", repeat_, "render N times and report the best time")
            ->check(CLI::Range(1, 1000000))->capture_default_str();
        cmd.add_flag("--quiet", quiet_, "print nothing on success (no progress either)");
        cmd.add_flag("--progress", progress_, "report the pixels rendered on stderr even when it is not a terminal");
        cmd.add_flag("--no-binning", no_binning_, "test every sphere for every packet (same answers, slower)");
    }

    int run() const override {
        const auto wall_start = std::chrono::steady_clock::now();
        if (output_ == "-" && hits_ == "-") return fail("-o - and --hits -: only one output can be standard output");
        const auto loaded = load_and_build(scene_);
        if (!loaded) return fail(loaded.error());
        const scenefile::SceneDescription& desc = loaded->description;
        const ResolvedView rv = resolve_view(desc, view_);
        if (const std::string err = check_pixel_count(rv); !err.empty()) return fail(err);
        const ViewPlane& view = rv.view;
        const std::string png_path = output_.empty() ? desc.name + ".png" : output_;
        if (const std::string err = check_extension(png_path, "PNG", "render"); !err.empty()) return fail(err);
        const std::optional<Format> given =
            hits_format_->count() > 0 ? std::optional(to_format(hits_format_name_)) : std::nullopt;
        const auto hits_format = answers_format(hits_, given, "--hits-format " + hits_format_name_, "--hits");
        if (!hits_.empty() && !hits_format) return fail(hits_format.error());
        // Both would be committed to one file and only the last would survive.
        if (!hits_.empty() && scenefile::same_file(png_path, hits_))
            return fail(hits_ + ": --hits names the same file as -o " + png_path + " (each output needs its own file)");

        RenderOptions options;
        options.precision = to_precision(scene_.precision);
        options.tracer = to_tracer(tracer_);
        options.threads = threads_;
        options.binning = !no_binning_;
        std::vector<std::string> camera_changed;
        const auto camera = camera_.apply(desc.camera, camera_changed);
        if (!camera) return fail(camera.error());
        options.camera = *camera;
        // The kernel's messages start with what they are about: name that thing's sources.
        auto source_for = [&](const std::string& message) {
            if (message.starts_with("render: cannot start")) return "--threads " + std::to_string(threads_);
            return message.starts_with("camera") ? source_of(desc.origin, camera_changed) : rv.source();
        };
        // Create every output first: an unwritable directory fails before any work, and
        // no file is replaced unless all of them were written completely.
        auto png = scenefile::Output::open(png_path);
        if (!png) return fail(png.error());
        std::optional<scenefile::Output> hits;
        if (!hits_.empty()) {
            auto file = scenefile::Output::open(hits_);
            if (!file) return fail(file.error());
            hits.emplace(std::move(file).value());
        }

        const ToneMap tone = to_tone(tone_);
        Image8 image;
        Frame frame;
        double best = 1e300;
        RenderProgress watch(progress_wanted(progress_, quiet_), double(view.hres) * double(view.vres) * repeat_);
        options.progress = watch.counter();
        for (int i = 0; i < repeat_; ++i) {
            const auto start = std::chrono::steady_clock::now();
            // Straight to display bytes, unless per-pixel hits are wanted too.
            const Status st = hits ? render_into(frame, loaded->scene, view, options)
                                   : render_image(image, loaded->scene, view, options, tone);
            if (st != Status::ok) {  // render() says why, before it allocates anything
                watch.stop(false);
                const auto why = render(loaded->scene, view, options);
                return fail(why ? rv.source() + ": " + to_string(st) : source_for(why.error()) + ": " + why.error());
            }
            best = std::min(best, seconds_since(start));
        }
        watch.stop(true);
        try {
            if (hits) image = display(frame, view.gamma, tone, threads_);
        } catch (const std::bad_alloc&) {
            return fail(png->name() + ": out of memory mapping the frame to an image");
        }

        if (auto err = scenefile::write_png(png->stream(), image, png->name())) return fail(*err);
        if (hits) {
            if (auto err = write_hits(*hits, *hits_format, frame, options.precision == Precision::f32)) return fail(*err);
            if (auto err = hits->commit()) return fail(*err);
        }
        if (auto err = png.value().commit()) return fail(*err);
        if (quiet_) return 0;

        // The summary goes to stderr when the PNG or the hits go to standard output.
        std::FILE* report = png->is_stdout() || (hits && hits->is_stdout()) ? stderr : stdout;
        const double rays = double(view.hres) * double(view.vres);
        const std::string runs = repeat_ == 1 ? "1 render" : "best of " + std::to_string(repeat_) + " renders";
        std::fprintf(report, "%s: %dx%d, %s, %.0f rays in %.3f ms (%s), %.1f Mrays/s; %.3f ms in all -> %s\n",
                     desc.name.c_str(), view.hres, view.vres, scene_.precision.c_str(), rays, best * 1e3, runs.c_str(),
                     rays / best * 1e-6, seconds_since(wall_start) * 1e3, png->name().c_str());
        return std::fflush(report) == 0 ? 0 : fail("cannot write to standard output");
    }

private:
    SceneOptions scene_;
    std::string output_;
    std::string tracer_ = "colour";
    std::string tone_ = "max-to-one";
    int threads_ = 0;
    ViewOverrides view_;
    CameraOptions camera_;
    std::string hits_;
    CLI::Option* hits_format_ = nullptr;
    std::string hits_format_name_ = "csv";
    int repeat_ = 1;
    bool quiet_ = false;
    bool progress_ = false;
    bool no_binning_ = false;
};

}  // namespace

std::unique_ptr<Command> add_render_command(CLI::App& app) { return std::make_unique<RenderCommand>(app); }

}  // namespace lanecast::cli
