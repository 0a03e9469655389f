#pragma once
/// \file paths.hpp
/// The kernel paths that compute t, run on a case exactly as a host would call them: the
/// general packet, the coherent packet, the stream and the renderer (binned or not).
#include <numerics/case_set.hpp>

#include <vector>

namespace numerics {

/// A way of asking the kernel for hits.
enum class Path {
    packet,           ///< Scene::intersect(RayPacket), 8 rays at a time, last packet masked
    stream,           ///< Scene::intersect(span<Ray>) over all rays at once
    coherent,         ///< Scene::intersect(CoherentPacket) (ortho cases: d = (0, 0, −1))
    render_binned,    ///< lanecast::render, RenderOptions::binning = true
    render_unbinned,  ///< lanecast::render, RenderOptions::binning = false
};
inline constexpr Path kAllPaths[] = {Path::packet, Path::stream, Path::coherent, Path::render_binned,
                                     Path::render_unbinned};

/// "packet", "stream", "coherent", "render-binned", "render-unbinned".
[[nodiscard]] const char* to_string(Path p) noexcept;

/// Whether `p` can cast the rays of a case drawn in `m`: coherent needs shared directions,
/// the renderer needs the pixel rays of a view plane.
[[nodiscard]] bool applicable(Path p, Mode m) noexcept;

/// The case's scene with formulation `q` on ISA `isa`, built for both precisions when it can
/// be (else for double only: supports_float() is then false).
[[nodiscard]] lanecast::Expected<lanecast::Scene> build_scene(const Case& c, lanecast::Quadratic q, lanecast::Isa isa);

/// The rays of a case as precision T holds them: each double component rounded to T, or for
/// an ortho case the renderer's pixel rays, computed in T as T(s)·T(c − hres/2 + 0.5) and
/// T(s)·T(r − vres/2 + 0.5) at z = T(zw) (eq. 3.10; the bracket is a half-integer, exact),
/// row 0 first, left to right, d = (0, 0, −1).
template <class T>
[[nodiscard]] std::vector<lanecast::Ray<T>> rays_in(const Case& c);

/// The kernel's hits for `rays` (= rays_in<T>(c)) through `path`, or a one-line error
/// (a Status other than ok, a path not applicable to the rays).
template <class T>
[[nodiscard]] lanecast::Expected<std::vector<lanecast::Hit<T>>> cast(const lanecast::Scene& scene, const Case& c,
                                                                     const std::vector<lanecast::Ray<T>>& rays, Path path);

}  // namespace numerics
