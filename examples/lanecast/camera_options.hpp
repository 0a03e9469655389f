#pragma once
/// \file camera_options.hpp
/// `render --camera orthographic|pinhole --eye X,Y,Z --look-at X,Y,Z --up X,Y,Z --distance D
/// --zoom Z` (docs/design.md §13): values not given come from the scene file's camera, then
/// from PinholeCamera's defaults.
#include <lanecast/render.hpp>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace lanecast::cli {

/// The camera options as given (unset = not on the command line).
class CameraOptions {
public:
    /// Registers the options on `cmd`.
    void add_to(CLI::App& cmd);

    /// The scene's camera with the options applied, and the names of the options that changed
    /// it (for messages). A pinhole option implies --camera pinhole; with an explicit
    /// `--camera orthographic` it is an error ("--eye: a pinhole option, but --camera orthographic").
    /// Validation of the result is left to the kernel (check_camera).
    [[nodiscard]] Expected<Camera> apply(const Camera& scene_camera, std::vector<std::string>& changed) const;

private:
    std::string projection_;
    std::optional<Vec3> eye_, look_at_, up_;
    std::optional<double> distance_, zoom_;
};

}  // namespace lanecast::cli
