#pragma once
/// \file commands.hpp
/// The subcommands of the `lanecast` tool (docs/design.md §11). Each `add_*` registers a
/// subcommand whose options fill the returned object; `run()` executes it after parsing and
/// returns the exit status (0, or kExitError after printing one line on stderr).
#include "common_options.hpp"

#include <CLI/CLI.hpp>

#include <memory>

namespace lanecast::cli {

/// A subcommand whose options are bound to the derived object's members.
class Command {
public:
    explicit Command(CLI::App* subcommand) : subcommand_(subcommand) {}
    virtual ~Command() = default;
    Command(const Command&) = delete;
    Command& operator=(const Command&) = delete;

    /// True if this subcommand was named on the command line.
    [[nodiscard]] bool selected() const { return subcommand_->parsed(); }
    /// Executes it. Precondition: selected() after a successful parse.
    [[nodiscard]] virtual int run() const = 0;

protected:
    [[nodiscard]] CLI::App& subcommand() const { return *subcommand_; }

private:
    CLI::App* subcommand_;
};

/// `render`: a scene through its view plane to a PNG (and optionally the hits as CSV).
[[nodiscard]] std::unique_ptr<Command> add_render_command(CLI::App& app);
/// `cast`: rays (CSV or .npy) to answers (CSV or .npy), through the stream entry point.
[[nodiscard]] std::unique_ptr<Command> add_cast_command(CLI::App& app);
/// `scenes`: one line per built-in scene.
[[nodiscard]] std::unique_ptr<Command> add_scenes_command(CLI::App& app);

}  // namespace lanecast::cli
