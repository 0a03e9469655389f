#pragma once
/// \file view_plane.hpp
/// The chapter's ViewPlane (Listing 3.10, sec. 3.6.3) plus the plane's z and the tone map.
/// Pixel size, gamma and zw are double (the book has float) so that a scene file's values
/// reach the kernel and the reference unrounded; render_scene converts them to Real.
#include <scalar_ref/tone_map.hpp>

namespace scalar_ref {

/// hres × vres pixels of size s at z = zw; rays along −z; row 0 is the bottom row.
/// Defaults: 200 × 200, s = 1, gamma = 1, zw = 100 (the chapter's hard-wired value), max-to-one.
struct ViewPlane {
    int hres = 200;                        ///< horizontal resolution (columns), > 0
    int vres = 200;                        ///< vertical resolution (rows), > 0
    double s = 1.0;                        ///< pixel size
    double gamma = 1.0;                    ///< monitor gamma
    double inv_gamma = 1.0;                ///< 1 / gamma, kept in step by set_gamma
    double zw = 100.0;                     ///< z of the view plane (ray origins)
    ToneMap tone_map = ToneMap::max_to_one;  ///< tone-mapping operator for display_pixel

    /// Sets the number of columns.
    void set_hres(int h) { hres = h; }
    /// Sets the number of rows.
    void set_vres(int v) { vres = v; }
    /// Sets the pixel size.
    void set_pixel_size(double size) { s = size; }
    /// Sets gamma and inv_gamma = 1/gamma.
    void set_gamma(double g) { gamma = g; inv_gamma = 1.0 / g; }
    /// Sets the view plane's z.
    void set_zw(double z) { zw = z; }
    /// Selects the tone-mapping operator.
    void set_tone_map(ToneMap t) { tone_map = t; }
};

}  // namespace scalar_ref
