#pragma once
/// \file render.hpp
/// Views and their renders: the chapter's view plane, the orthographic and pinhole cameras, the
/// tracers and the display pipeline (docs/design.md §10, §13).
#include <lanecast/scene.hpp>
#include <lanecast/threads.hpp>

#include <atomic>
#include <cstdint>
#include <string>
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

/// The pinhole camera of Suffern ch. 8 (docs/design.md §13): eye e, look-at point l, up vector,
/// view-plane distance d and zoom z. w = (e − l)/|e − l|, u = (up × w)/|up × w|, v = w × u;
/// pixel (r, c) of the view plane (hres × vres, pixel size s) has x = (s/z)(c − hres/2 + 0.5),
/// y = (s/z)(r − vres/2 + 0.5) (row 0 = bottom) and the ray o = e, direction x u + y v − d w,
/// normalized (see pinhole_ray for the exact rounding).
struct PinholeCamera {
    Vec3 eye{0, 0, 500};
    Vec3 look_at{};
    Vec3 up{0, 1, 0};
    double distance = 400;  ///< d, finite and > 0
    double zoom = 1;        ///< z, finite and > 0
};

/// Which camera a render uses: the chapter's orthographic view plane (rays along −z from
/// z = zw, docs/design.md §10) or the pinhole camera (its rays share the eye as origin).
enum class Projection { orthographic, pinhole };

/// The camera of a render. `pinhole` is read only when projection == pinhole; the view plane's
/// zw applies to the orthographic projection only.
struct Camera {
    Projection projection = Projection::orthographic;
    PinholeCamera pinhole{};
};

/// What a render's hit pass touched (docs/design.md §10, §13), filled when RenderOptions::stats
/// is set: the numbers behind "a view touches only what it needs". Counts are summed over the
/// render's threads and do not depend on their number.
struct RenderStats {
    std::uint64_t nodes_visited = 0;   ///< BVH nodes whose 8 children were tested (culled renders)
    std::uint64_t leaves_visited = 0;  ///< BVH leaves whose spheres were projected
    std::uint64_t sphere_tiles = 0;    ///< sphere–tile pairs handed to the tile kernel
    std::uint64_t spheres_tested = 0;  ///< distinct spheres solved for at least one pixel
};

struct RenderOptions {
    Precision precision = Precision::f32;
    Tracer tracer = Tracer::colour;
    int threads = 0;       ///< 0 = all cores that can be started, else exactly this many (see kMaxThreads)
    bool binning = true;   ///< cull by screen tiles, through the BVH at scale (same answers, faster)
    Camera camera{};       ///< orthographic by default
    RenderStats* stats = nullptr;  ///< when set, overwritten with the hit pass's counts
    /// When set, read by the hit pass between rows of tiles (or regions): once it is true the
    /// rest is skipped and the call returns as usual with the buffers partly written (what was
    /// not reached keeps its earlier contents). For a host that cancels a long render from
    /// another thread (the Python module on Ctrl-C, docs/design.md §16); the outputs of a
    /// stopped render are to be discarded.
    const std::atomic<bool>* stop = nullptr;
    /// When set, the hit pass adds to it the pixels whose hits it has found, a row of tiles, a
    /// row or a region at a time: a render that completes adds hres·vres (shading and the image
    /// are not counted). Read it from another thread to report progress (`lanecast render
    /// --progress`); the caller sets it to 0 before the render if it wants a count per render.
    std::atomic<std::uint64_t>* progress = nullptr;
};

/// Why `camera` cannot render (one line, e.g. "camera: eye equals look_at"), or "" when it can.
/// A pinhole camera is refused when e = l, up is zero, not finite or parallel to w, any
/// coordinate is not finite, or d or z is not finite and > 0.
[[nodiscard]] LANECAST_API std::string check_camera(const Camera& camera);

/// The ray of pixel (row, column) of a pinhole view in precision T (float or double), exactly
/// as the renderer casts it: u, v, w computed in double and rounded to T; x and y computed in
/// double and rounded to T; then, in T and in this order, D = (x·u + y·v) − (d·w) per
/// component (d·w rounded from double), a = (Dx² + Dy²) + Dz², direction D · (1/√a).
/// Precondition: check_camera(camera) is empty and the view plane is valid.
template <class T>
[[nodiscard]] LANECAST_API Ray<T> pinhole_ray(const PinholeCamera& camera, const ViewPlane& vp, int row, int column);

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

/// Which buffers a render call fills: a Frame (render, render_into) or an Image8 (render_image).
enum class RenderOutput { frame, image };

/// Whether a render can run, checked before anything is allocated (docs/design.md §17): the
/// view and options are validated as render() does (threads by check_threads), then the bytes the call would allocate —
/// the Frame (24 bytes a pixel) and/or the image (3 bytes a pixel) plus the hit pass's workspace —
/// are compared with the memory available to the process: the tightest of RLIMIT_AS (less the
/// address space in use, and less 72 MiB per worker thread for its stack and malloc arena),
/// RLIMIT_DATA, the cgroup's memory.max and MemAvailable, less 32 MiB. Requests of 64 MiB or
/// less are not compared. Returns the estimate, or a one-line message naming the request and its
/// needs, e.g. "render 12000x12000 (depth tracer, float): needs 3296.0 MiB (...) but 612.4 MiB is
/// available (RLIMIT_AS)". Last, the render's threads are started and ended (where RLIMIT_NPROC
/// can refuse one): with threads = 0 the render uses those that could be started, with an explicit
/// count it fails unless all could be ("render: cannot start 4 threads (1 could be started):
/// Resource temporarily unavailable", ErrorCode::out_of_memory). Every render entry runs this
/// check; an allocation that fails all the same is reported as Status::out_of_memory, never as an
/// exception.
[[nodiscard]] LANECAST_API Expected<std::size_t> check_render(const Scene& scene, const ViewPlane& vp,
                                                              const RenderOptions& opt = {},
                                                              RenderOutput out = RenderOutput::frame);

/// Renders `scene` through `vp` with `opt.camera`. Fails with a message on an invalid view plane
/// (hres, vres > 0, pixel_size finite > 0, gamma finite > 0, zw finite; for float, pixel
/// size and origins within float's range), an invalid camera (check_camera), an
/// unsupported precision or buffers beyond the memory available (see check_render).
/// render_into and render_image return Status::invalid_argument, unsupported_precision or
/// out_of_memory then. Codes: invalid_view, beyond_float_range (float origins: render in
/// double), invalid_camera, invalid_argument (threads outside 0..kMaxThreads), unsupported_precision,
/// out_of_memory (also: threads that cannot be started). Never throws.
[[nodiscard]] LANECAST_API Expected<Frame> render(const Scene& scene, const ViewPlane& vp,
                                     const RenderOptions& opt = {});

/// Same, reusing `frame`'s buffers. Status::out_of_memory when a buffer cannot be allocated.
[[nodiscard]] LANECAST_API Status render_into(Frame& frame, const Scene& scene, const ViewPlane& vp,
                                 const RenderOptions& opt = {});

/// Renders straight to display bytes: for the colour tracer the hit pass writes each pixel's
/// tone-mapped, gamma-corrected colour (mapped once per object) without a Frame — the fast path
/// when only the picture is wanted. Other tracers go through render_into and display.
/// Equal to display(render(...), vp.gamma, tone) byte for byte.
[[nodiscard]] LANECAST_API Status render_image(Image8& image, const Scene& scene, const ViewPlane& vp,
                                  const RenderOptions& opt = {}, ToneMap tone = ToneMap::max_to_one);

/// Tone map, gamma (when != 1), then c ↦ (int)(255 c) per component; rows flipped to top first.
/// `threads` map rows in parallel (0 = all cores, as RenderOptions::threads; a negative count
/// is one thread, one above kMaxThreads is kMaxThreads, and threads that cannot be started are
/// left out); the bytes are the same for any count.
[[nodiscard]] LANECAST_API Image8 display(const Frame& frame, double gamma, ToneMap tone = ToneMap::max_to_one,
                                          int threads = 1);

}  // namespace lanecast
