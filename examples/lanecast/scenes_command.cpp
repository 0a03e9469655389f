#include "commands.hpp"

#include <lanecast/scenefile/builtin_scenes.hpp>

#include <cstdio>

namespace lanecast::cli {
namespace {

class ScenesCommand final : public Command {
public:
    explicit ScenesCommand(CLI::App& app)
        : Command(app.add_subcommand("scenes", "list the built-in scenes")) {}

    /// One line per scene: name, object count, resolution, source.
    int run() const override {
        for (const auto& name : scenefile::builtin_scene_names()) {
            const auto d = scenefile::load_builtin(name);
            if (!d) return fail(d.error());
            std::printf("%-30s %7zu objects  %4dx%-4d  %s\n", d->name.c_str(), d->object_count,
                        d->view.hres, d->view.vres, d->source.c_str());
        }
        return std::fflush(stdout) == 0 ? 0 : fail("cannot write to standard output");
    }
};

}  // namespace

std::unique_ptr<Command> add_scenes_command(CLI::App& app) { return std::make_unique<ScenesCommand>(app); }

}  // namespace lanecast::cli
