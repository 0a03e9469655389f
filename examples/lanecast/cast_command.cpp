// `lanecast cast`: rays from CSV or .npy (told apart by content), streamed through the kernel to
// answers in either format (docs/design.md §11, §14, §15).
#include "cast_job.hpp"
#include "choices.hpp"
#include "commands.hpp"
#include "formats.hpp"
#include "progress.hpp"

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

#include <sys/stat.h>

namespace lanecast::cli {
namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

int close_unless_stdin(std::FILE* f) { return f == stdin ? 0 : std::fclose(f); }

/// The bytes from the position of `in` to its end when it is a regular file, else 0 (unknown).
double bytes_left(std::FILE* in) {
    struct stat st{};
    if (fstat(fileno(in), &st) != 0 || !S_ISREG(st.st_mode)) return 0;
    const off_t at = ftello(in);
    return at < 0 || at >= st.st_size ? 0 : double(st.st_size - at);
}

class CastCommand final : public Command {
public:
    explicit CastCommand(CLI::App& app)
        : Command(app.add_subcommand("cast", "intersect rays (ox,oy,oz,dx,dy,dz[,tmin,tmax] per row) with a scene")) {
        CLI::App& cmd = subcommand();
        add_scene_options(cmd, scene_, true);
        cmd.add_option("--rays", rays_, "rays file (CSV or .npy, told apart by content; - = standard input)")->required();
        cmd.add_option("-o,--output", output_, "answers file (- = standard output, the default)")->capture_default_str();
        format_ = cmd.add_option("--format", format_name_, "the rays' format, csv or npy (default: by content)")
                      ->check(CLI::IsMember({"csv", "npy"}));
        output_format_ = cmd.add_option("--output-format", output_format_name_,
                                        "the answers' format, csv or npy (default: npy for -o *.npy, else csv)")
                             ->check(CLI::IsMember({"csv", "npy"}));
        cmd.add_option("--query", query_, "nearest (id,t per ray) or occluded (1 or 0 per ray)")
            ->check(CLI::IsMember({"nearest", "occluded"}))->capture_default_str();
        cmd.add_flag("--progress", progress_, "report progress on stderr even when it is not a terminal");
        cmd.add_flag("--quiet", quiet_, "no progress, even on a terminal");
        add_threads_option(cmd, threads_);
    }

    int run() const override {
        if (scene_.scene == "-" && rays_ == "-")
            return fail("--scene - and --rays -: only one input can be standard input");
        const std::optional<Format> given =
            output_format_->count() > 0 ? std::optional(to_format(output_format_name_)) : std::nullopt;
        const auto answers = answers_format(output_, given, "--output-format " + output_format_name_, "cast");
        if (!answers) return fail(answers.error());
        const std::string origin = scenefile::input_name(rays_);
        File in(rays_ == "-" ? stdin : std::fopen(rays_.c_str(), "rb"), &close_unless_stdin);
        if (!in) return fail(origin + ": cannot open: " + std::strerror(errno));
        const bool npy = (format_->count() > 0 ? to_format(format_name_) : sniff_format(in.get())) == Format::npy;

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
        // Progress counts npy rays, or the bytes of a CSV file (none for a pipe: no time left).
        Progress progress(progress_wanted(progress_, quiet_), header ? double(header->rows) : bytes_left(in.get()),
                          "lanecast cast");
        const CastJob job{loaded->scene, query_ == "occluded" ? Query::occluded : Query::nearest, workers,
                          in.get(), origin, out.value(), *answers, progress};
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
    CLI::Option* output_format_ = nullptr;
    std::string output_format_name_ = "csv";
    bool progress_ = false;
    bool quiet_ = false;
    std::string query_ = "nearest";
    int threads_ = 0;
};

}  // namespace

std::unique_ptr<Command> add_cast_command(CLI::App& app) { return std::make_unique<CastCommand>(app); }

}  // namespace lanecast::cli
