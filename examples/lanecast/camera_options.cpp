#include "camera_options.hpp"

#include <charconv>
#include <cmath>

namespace lanecast::cli {
namespace {

/// "X,Y,Z": three numbers (std::from_chars, whole fields); NaN and inf are left to check_camera.
bool parse_vec3(const std::string& text, Vec3& v) {
    double* out[3] = {&v.x, &v.y, &v.z};
    const char* p = text.data();
    const char* end = text.data() + text.size();
    for (int i = 0; i < 3; ++i) {
        if (p < end && *p == '+') ++p;
        const auto [q, ec] = std::from_chars(p, end, *out[i]);
        if (ec != std::errc() || (i < 2 && (q == end || *q != ','))) return false;
        p = q + (i < 2 ? 1 : 0);
    }
    return p == end;
}

void add_vec3(CLI::App& cmd, const char* name, std::optional<Vec3>& target, const char* help) {
    cmd.add_option_function<std::string>(
           name,
           [&target, name](const std::string& text) {
               Vec3 v;
               if (!parse_vec3(text, v))
                   throw CLI::ValidationError(name, "expected X,Y,Z (three comma-separated numbers), got \"" + text + "\"");
               target = v;
           },
           help)
        ->type_name("X,Y,Z");
}

/// A number (std::from_chars, the whole text); its range is left to check_camera.
void add_number(CLI::App& cmd, const char* name, std::optional<double>& target, const char* help) {
    cmd.add_option_function<std::string>(
           name,
           [&target, name](const std::string& text) {
               double v = 0;
               const char* begin = text.data() + (text.starts_with("+") ? 1 : 0);
               const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), v);
               if (ec != std::errc() || end != text.data() + text.size())
                   throw CLI::ValidationError(name, "expected a number, got \"" + text + "\"");
               target = v;
           },
           help)
        ->type_name("NUMBER");
}

}  // namespace

void CameraOptions::add_to(CLI::App& cmd) {
    cmd.add_option("--camera", projection_, "orthographic or pinhole (default: the scene's camera)")
        ->check(CLI::IsMember({"orthographic", "pinhole"}));
    add_vec3(cmd, "--eye", eye_, "pinhole eye point");
    add_vec3(cmd, "--look-at", look_at_, "pinhole look-at point");
    add_vec3(cmd, "--up", up_, "pinhole up vector");
    add_number(cmd, "--distance", distance_, "pinhole view-plane distance (> 0)");
    add_number(cmd, "--zoom", zoom_, "pinhole zoom (> 0)");
}

Expected<Camera> CameraOptions::apply(const Camera& scene_camera, std::vector<std::string>& changed) const {
    Camera c = scene_camera;
    const std::pair<const char*, bool> pinhole_options[] = {{"--eye", eye_.has_value()},
                                                            {"--look-at", look_at_.has_value()},
                                                            {"--up", up_.has_value()},
                                                            {"--distance", distance_.has_value()},
                                                            {"--zoom", zoom_.has_value()}};
    bool any_pinhole = false;
    for (const auto& [name, given] : pinhole_options) {
        if (!given) continue;
        if (projection_ == "orthographic")
            return Expected<Camera>::failure(std::string(name) + ": a pinhole option, but --camera orthographic");
        any_pinhole = true;
    }
    if (!projection_.empty()) {
        c.projection = projection_ == "pinhole" ? Projection::pinhole : Projection::orthographic;
        changed.emplace_back("--camera");
    } else if (any_pinhole) {
        c.projection = Projection::pinhole;
    }
    if (eye_) c.pinhole.eye = *eye_, changed.emplace_back("--eye");
    if (look_at_) c.pinhole.look_at = *look_at_, changed.emplace_back("--look-at");
    if (up_) c.pinhole.up = *up_, changed.emplace_back("--up");
    if (distance_) c.pinhole.distance = *distance_, changed.emplace_back("--distance");
    if (zoom_) c.pinhole.zoom = *zoom_, changed.emplace_back("--zoom");
    return c;
}

}  // namespace lanecast::cli
