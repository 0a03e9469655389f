#pragma once
/// \file render.hpp
/// The chapter's orthographic view plane, tracers, and display pipeline (DESIGN.md §10).
#include <lanecast/scene.hpp>

#include <cstdint>
#include <vector>

namespace lanecast {

/// The view plane: hres × vres pixels of size `pixel_size` at z = zw, rays along -z.
/// Pixel (r, c) has origin x = s(c − hres/2 + 0.5), y = s(r − vres/2 + 0.5) (eq. 3.10);
/// row 0 is the bottom row.
struct ViewPlane {
    int hres = 200;
    int vres = 200;
    double pixel_size = 1.0;
    double gamma = 1.0;
    double zw = 100.0;
};

/// What a hit becomes: the object's colour (MultipleObjects), a grey depth ramp
/// (near = white, over the frame's hit t range), the normal as (n + 1)/2, or a colour per id.
enum class Tracer { colour, depth, normal, id };

/// Tone mapping before gamma (sec. 3.8): scale by the largest component when it exceeds 1,
/// or show any out-of-gamut colour as red.
enum class ToneMap { max_to_one, clamp_to_colour };

enum class Precision { f32, f64 };

struct RenderOptions {
    Precision precision = Precision::f32;
    Tracer tracer = Tracer::colour;
    int threads = 0;       ///< 0 = all cores
    bool binning = true;   ///< bin spheres into screen tiles (same answers, faster)
};

/// The per-pixel result of a render, row 0 = bottom row, left to right.
struct Frame {
    int hres = 0, vres = 0;
    std::vector<std::int32_t> id;  ///< -1 on a miss
    std::vector<double> t;         ///< +inf on a miss (float renders widened exactly)
    std::vector<Color> rgb;        ///< tracer output, linear, before tone mapping
};

/// An 8-bit RGB image, rows top to bottom (as PNG stores them).
struct Image8 {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;
};

/// Renders `scene` through `vp`. Fails with a message on an invalid view plane
/// (hres, vres > 0, pixel_size finite > 0, gamma finite > 0, zw finite; for float, pixel
/// size and origins within float's range) or an
/// unsupported precision.
[[nodiscard]] Expected<Frame> render(const Scene& scene, const ViewPlane& vp,
                                     const RenderOptions& opt = {});

/// Same, reusing `frame`'s buffers.
[[nodiscard]] Status render_into(Frame& frame, const Scene& scene, const ViewPlane& vp,
                                 const RenderOptions& opt = {});

/// Renders straight to display bytes: for the colour tracer the hit pass writes each pixel's
/// tone-mapped, gamma-corrected colour (mapped once per object) without a Frame — the fast path
/// when only the picture is wanted. Other tracers go through render_into and display.
/// Equal to display(render(...), vp.gamma, tone) byte for byte.
[[nodiscard]] Status render_image(Image8& image, const Scene& scene, const ViewPlane& vp,
                                  const RenderOptions& opt = {}, ToneMap tone = ToneMap::max_to_one);

/// Tone map, gamma (when != 1), then c ↦ (int)(255 c) per component; rows flipped to top first.
[[nodiscard]] Image8 display(const Frame& frame, double gamma, ToneMap tone = ToneMap::max_to_one);

}  // namespace lanecast
