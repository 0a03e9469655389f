// `lanecast cast`: rays from CSV or .npy, streamed through the kernel (docs/design.md §11, §14, §15).
#include "cast_job.hpp"
#include "choices.hpp"
#include "commands.hpp"

#include <lanecast/threads.hpp>
#include <lanecast/scenefile/npy.hpp>
#include <lanecast/scenefile/output.hpp>
#include <lanecast/scenefile/text_file.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <thread>

namespace lanecast::cli {
namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

int close_unless_stdin(std::FILE* f) { return f == stdin ? 0 : std::fclose(f); }

class CastCommand final : public Command {
public:
    explicit CastCommand(CLI::App& app)
        : Command(app.add_subcommand("cast", "intersect rays (ox,oy,oz,dx,dy,dz[,tmin,tmax] per row) with a scene")) {
        CLI::App& cmd = subcommand();
        add_scene_options(cmd, scene_, true);
        cmd.add_option("--rays", rays_, "rays file (CSV or .npy; - = standard input)")->required();
        cmd.add_option("-o,--output", output_, "answers file (- = standard output, the default)")->capture_default_str();
        format_ = cmd.add_option("--format", format_name_, "csv or npy (default: npy if --rays ends in .npy)")
                      ->check(CLI::IsMember({"csv", "npy"}));
        cmd.add_option("--query", query_, "nearest (id,t per ray) or occluded (1 or 0 per ray)")
            ->check(CLI::IsMember({"nearest", "occluded"}))->capture_default_str();
        add_threads_option(cmd, threads_);
    }

    int run() const override {
        if (scene_.scene == "-" && rays_ == "-")
            return fail("--scene - and --rays -: only one input can be standard input");
        const std::string origin = scenefile::input_name(rays_);
        File in(rays_ == "-" ? stdin : std::fopen(rays_.c_str(), "rb"), &close_unless_stdin);
        if (!in) return fail(origin + ": cannot open: " + std::strerror(errno));
        const bool npy = format_->count() > 0 ? format_name_ == "npy" : rays_.ends_with(".npy");

        SceneOptions scene = scene_;
        std::optional<scenefile::NpyRays> header;
        if (npy) {
            auto h = scenefile::read_npy_rays_header(in.get(), origin);
            if (!h) return fail(h.error());
            const char* dtype = h->item_size == 4 ? "float" : "double";
            if (precision_given() && scene.precision != dtype)
                return fail("--precision " + scene.precision + ": " + origin + " holds " + dtype +
                            " rays (an npy cast answers in the rays' own precision)");
            scene.precision = dtype;
            header = *h;
        }
        const auto loaded = load_and_build(scene);
        if (!loaded) return fail(loaded.error());
        auto out = scenefile::Output::open(output_);
        if (!out) return fail(out.error());

        // All cores: as many workers as can be started; an explicit count: exactly that many.
        const int cores = int(std::min(unsigned(kMaxThreads), std::max(1u, std::thread::hardware_concurrency())));
        const Workers workers{threads_ > 0 ? threads_ : cores, threads_ > 0};
        const CastJob job{loaded->scene, query_ == "occluded" ? Query::occluded : Query::nearest, workers,
                          in.get(), origin, out.value()};
        const auto err = npy ? cast_npy(job, *header) : cast_csv(job, to_precision(scene.precision));
        // The pipeline's own errors name no file: a thread count, or the rays being read.
        if (err && err->starts_with("cast: cannot start")) return fail("--threads " + std::to_string(threads_) + ": " + *err);
        if (err && err->starts_with("cast: ")) return fail(origin + ": " + *err);
        if (err) return fail(*err);
        if (auto commit_err = out.value().commit()) return fail(*commit_err);
        return 0;
    }

private:
    [[nodiscard]] bool precision_given() const { return subcommand().get_option("--precision")->count() > 0; }

    SceneOptions scene_;
    std::string rays_;
    std::string output_ = "-";
    CLI::Option* format_ = nullptr;
    std::string format_name_ = "csv";
    std::string query_ = "nearest";
    int threads_ = 0;
};

}  // namespace

std::unique_ptr<Command> add_cast_command(CLI::App& app) { return std::make_unique<CastCommand>(app); }

}  // namespace lanecast::cli
