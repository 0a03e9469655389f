#include "render_view.hpp"

#include <cstdio>

namespace lanecast::cli {

std::string source_of(const std::string& origin, const std::vector<std::string>& options) {
    if (options.empty()) return origin;
    std::string names;
    for (const auto& o : options) names += (names.empty() ? "" : "/") + o;
    return names + " (with " + origin + ")";
}

std::string ResolvedView::source() const { return source_of(origin, overrides); }

ResolvedView resolve_view(const scenefile::SceneDescription& desc, const ViewOverrides& o) {
    ResolvedView r{desc.view, desc.origin, {}};
    if (o.hres > 0) r.view.hres = o.hres, r.overrides.emplace_back("--hres");
    if (o.vres > 0) r.view.vres = o.vres, r.overrides.emplace_back("--vres");
    if (o.pixel_size > 0) r.view.pixel_size = o.pixel_size, r.overrides.emplace_back("--pixel-size");
    return r;
}

std::string check_pixel_count(const ResolvedView& v) {
    const long long pixels = static_cast<long long>(v.view.hres) * v.view.vres;
    if (pixels <= kMaxRenderPixels) return "";
    std::string who;
    for (const auto& o : v.overrides)
        if (o != "--pixel-size") who += (who.empty() ? "" : "/") + o;
    char text[160];
    std::snprintf(text, sizeof text, "%dx%d = %.3g pixels, more than the 2^28 a render allows", v.view.hres,
                  v.view.vres, static_cast<double>(pixels));
    return who.empty() ? v.origin + ": view_plane: " + text : who + ": " + text;
}

}  // namespace lanecast::cli
