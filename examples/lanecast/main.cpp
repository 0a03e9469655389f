/// \file main.cpp
/// `lanecast render | cast | scenes` (docs/design.md §11). Exit status 0 on success, 2 on any
/// error (including command-line errors), with one line "lanecast: ..." on stderr.
#include "commands.hpp"
#include "last_resort.hpp"

#include <lanecast/version.hpp>

#include <exception>
#include <memory>
#include <new>
#include <vector>

int main(int argc, char** argv) {
    using namespace lanecast::cli;
    install_last_resort();
    CLI::App app{"Ray casting of spheres and planes through orthographic and pinhole cameras (lanecast kernel).", "lanecast"};
    app.require_subcommand(1);
    app.set_version_flag("--version", lanecast::version_text(), "Print the version and this CPU's ISAs, then exit");
    std::vector<std::unique_ptr<Command>> commands;
    commands.push_back(add_render_command(app));
    commands.push_back(add_cast_command(app));
    commands.push_back(add_scenes_command(app));
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        if (app.get_subcommands().empty() && argc > 1 && argv[1][0] != '-')
            return fail("unknown subcommand \"" + std::string(argv[1]) + "\" (expected render, cast or scenes)");
        return fail(std::string(e.what()) + " (see lanecast --help)");
    }
    try {
        for (const auto& c : commands)
            if (c->selected()) return c->run();
    } catch (const std::bad_alloc&) {  // one the commands did not name (they catch their own)
        return fail(std::string(app.get_subcommands().front()->get_name()) + ": out of memory");
    } catch (const std::exception& e) {
        return fail(e.what());
    }
    return fail("no subcommand");
}
