#pragma once
/// \file render_view.hpp
/// The view a render uses: the scene's view plane with the command line's overrides, and
/// the real source of each value for error messages (the file, `<stdin>`, `built-in scene
/// NAME`, or the options that overrode it).
#include <lanecast/render.hpp>
#include <lanecast/scenefile/scene_file.hpp>

#include <string>
#include <vector>

namespace lanecast::cli {

/// "ORIGIN" when `options` is empty, else "--eye/--zoom (with ORIGIN)".
[[nodiscard]] std::string source_of(const std::string& origin, const std::vector<std::string>& options);

/// --hres, --vres, --pixel-size (0 = not given).
struct ViewOverrides {
    int hres = 0;
    int vres = 0;
    double pixel_size = 0;
};

/// The resolved view and where it came from.
struct ResolvedView {
    ViewPlane view;
    std::string origin;                  ///< the scene's origin
    std::vector<std::string> overrides;  ///< e.g. {"--hres", "--vres"}

    /// "ORIGIN" when nothing was overridden, else "--hres/--vres (with ORIGIN)".
    [[nodiscard]] std::string source() const;
};

/// Applies the overrides to the scene's view plane.
[[nodiscard]] ResolvedView resolve_view(const scenefile::SceneDescription& desc, const ViewOverrides& o);

/// The largest frame the kernel renders (render.hpp: more pixels would overflow int sizes).
inline constexpr long long kMaxRenderPixels = 1ll << 28;

/// "" or why the view is too large, naming the options that set its size when there are any:
/// "--hres/--vres: 100000x100000 = 1e+10 pixels, more than the 2^28 a render allows".
[[nodiscard]] std::string check_pixel_count(const ResolvedView& v);

}  // namespace lanecast::cli
