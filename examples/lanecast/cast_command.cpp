#include "choices.hpp"
#include "commands.hpp"

#include <scenefile/atomic_file.hpp>
#include <scenefile/rays_csv.hpp>

#include <cstdio>
#include <span>
#include <vector>

namespace lanecast::cli {
namespace {

/// Hits of `rays` through the stream entry point, formatted one `id,t` line per ray.
template <class T>
Expected<std::string> cast_all(const Scene& scene, std::span<const Ray<T>> rays) {
    std::vector<Hit<T>> hits(rays.size());
    const Status status = scene.intersect(rays, std::span<Hit<T>>(hits));
    if (status != Status::ok) return Expected<std::string>::failure(std::string("cast: ") + to_string(status));
    return scenefile::format_hits(std::span<const Hit<T>>(hits));
}

class CastCommand final : public Command {
public:
    explicit CastCommand(CLI::App& app)
        : Command(app.add_subcommand("cast", "intersect rays from a CSV file (ox,oy,oz,dx,dy,dz per line)")) {
        add_scene_options(subcommand(), scene_, true);
        subcommand().add_option("--rays", rays_, "rays file, one ox,oy,oz,dx,dy,dz per line")->required();
        subcommand().add_option("-o,--output", output_, "hits file (id,t per line); default standard output");
    }

    int run() const override {
        const auto loaded = load_and_build(scene_);
        if (!loaded) return fail(loaded.error());
        const auto rays = scenefile::load_rays_csv(rays_);
        if (!rays) return fail(rays.error());
        const Expected<std::string> text =
            to_precision(scene_.precision) == Precision::f32
                ? cast_all<float>(loaded->scene, scenefile::to_float(*rays))
                : cast_all<double>(loaded->scene, *rays);
        if (!text) return fail(text.error());
        if (!output_.empty()) {
            if (auto err = scenefile::write_file_atomic(output_, *text)) return fail(*err);
            return 0;
        }
        const bool written = std::fwrite(text->data(), 1, text->size(), stdout) == text->size();
        return written && std::fflush(stdout) == 0 ? 0 : fail("cannot write to standard output");
    }

private:
    SceneOptions scene_;
    std::string rays_;
    std::string output_;
};

}  // namespace

std::unique_ptr<Command> add_cast_command(CLI::App& app) { return std::make_unique<CastCommand>(app); }

}  // namespace lanecast::cli
