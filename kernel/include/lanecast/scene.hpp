#pragma once
/// \file scene.hpp
/// Scene description, validation and the immutable scene that answers ray queries.
#include <lanecast/export.hpp>
#include <lanecast/packet.hpp>
#include <lanecast/status.hpp>
#include <lanecast/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lanecast {

/// How the sphere quadratic is solved (docs/design.md §6).
enum class Quadratic {
    stable,    ///< Ray Tracing Gems ch. 7, eqs. 7–10 (default)
    textbook,  ///< the chapter's Listing 3.6
};

/// Which precisions a scene is built to answer.
enum class Precisions { both, float_only, double_only };

/// Instruction sets the kernel is compiled for; `best` picks the widest the CPU has,
/// unless the environment variable LANECAST_ISA (sse4.2|avx2|avx512) forces one.
enum class Isa { best, sse4_2, avx2, avx512 };

/// "sse4.2", "avx2", "avx512" or "best".
[[nodiscard]] LANECAST_API const char* to_string(Isa isa) noexcept;
/// The ISAs compiled into this build (CMake option LANECAST_ISAS; all three by default) that this
/// CPU runs, narrowest first. A default build on x86-64 always has sse4_2 here.
[[nodiscard]] LANECAST_API std::vector<Isa> supported_isas();
/// The ISAs compiled into this build (LANECAST_ISAS), narrowest first, whether or not this CPU
/// runs them.
[[nodiscard]] LANECAST_API std::vector<Isa> compiled_isas();

/// The acceleration structure over the spheres (docs/design.md §12). `automatic` builds a BVH
/// when the scene has more spheres than the measured crossover, and renders walk it from their
/// own crossovers on (§10, §13); `none` and `bvh` force either, for every query and render.
/// It changes speed only: every query returns the same id and the same t bits either way.
enum class Accel { automatic, none, bvh };

/// A sphere as described by the host.
struct SphereDesc {
    Vec3 center;
    double radius = 1;
    Color color{1, 1, 1};
};

/// A plane in point–normal form; the normal need not be unit length (normalized at build).
struct PlaneDesc {
    Vec3 point;
    Vec3 normal{0, 1, 0};
    Color color{1, 1, 1};
};

class Scene;

/// Collects objects in insertion order; `build` validates and freezes them.
/// The n-th object added (spheres and planes counted together) has id n.
class LANECAST_API SceneBuilder {
public:
    SceneBuilder& add(const SphereDesc& s);
    SceneBuilder& add(const PlaneDesc& p);
    /// Roots are accepted only if epsilon < t < +inf. Default 1e-6.
    SceneBuilder& epsilon(double e);
    SceneBuilder& quadratic(Quadratic q);
    SceneBuilder& background(Color c);
    /// Force an ISA; the default `best` honours LANECAST_ISA.
    SceneBuilder& isa(Isa i);
    /// Choose the acceleration structure (default `automatic`).
    SceneBuilder& accel(Accel a);
    /// Reserve room for `n` objects (a host adding millions avoids regrowth). A hint: if the
    /// room cannot be allocated nothing happens. Neither add nor reserve throws; an object
    /// that cannot be stored makes build() fail with ErrorCode::out_of_memory.
    SceneBuilder& reserve(std::size_t n);

    /// Validates every object. Errors name the object index, its kind and the field,
    /// e.g. "object 2 (plane): normal: must be non-zero and finite". A scene whose values
    /// overflow float when squared is refused when float queries are asked for. Failures carry an
    /// ErrorCode (invalid_object, beyond_float_range, too_many_objects, invalid_argument,
    /// unsupported_isa, out_of_memory); build never throws.
    [[nodiscard]] Expected<Scene> build(Precisions p = Precisions::both) const;

    /// The planes added so far, in the order added, as given (normals not normalized): what a
    /// host needs to rebuild the same scene, since Scene::plane returns the normalized normal
    /// and normalizing it again can change its last bits.
    [[nodiscard]] std::span<const PlaneDesc> planes() const noexcept { return planes_; }

private:
    // Descriptions by kind; slot_[id] is the index into spheres_, or into planes_ with bit 31
    // set (the layout the built scene keeps, so build copies instead of re-sorting).
    std::vector<SphereDesc> spheres_;
    std::vector<PlaneDesc> planes_;
    std::vector<std::uint32_t> slot_;
    double epsilon_ = 1e-6;
    Quadratic quadratic_ = Quadratic::stable;
    Color background_{};
    Isa isa_ = Isa::best;
    Accel accel_ = Accel::automatic;
    bool add_failed_ = false;  ///< an add ran out of memory: build() reports out_of_memory
    friend class Scene;
};

/// Immutable, cheap to copy (shared), safe to query from many threads at once.
class LANECAST_API Scene {
public:
    [[nodiscard]] std::size_t size() const noexcept;
    [[nodiscard]] std::size_t sphere_count() const noexcept;
    [[nodiscard]] std::size_t plane_count() const noexcept;
    [[nodiscard]] bool is_sphere(int id) const noexcept;
    /// Precondition for the accessors: 0 <= id < size() and the object has that kind.
    /// A sphere as stored: its description exactly, except in a float-only scene, which keeps
    /// (and answers with) the centre and radius rounded to float.
    [[nodiscard]] SphereDesc sphere(int id) const;
    [[nodiscard]] PlaneDesc plane(int id) const;  ///< normal returned normalized
    [[nodiscard]] Color color(int id) const;
    [[nodiscard]] Color background() const noexcept;
    [[nodiscard]] double epsilon() const noexcept;
    [[nodiscard]] Quadratic quadratic() const noexcept;
    [[nodiscard]] Isa isa() const noexcept;  ///< the ISA actually chosen (never `best`)
    [[nodiscard]] bool supports_float() const noexcept;
    [[nodiscard]] bool supports_double() const noexcept;
    /// The kernel variant chosen for this scene, e.g. "isa=avx512 quadratic=stable objects=35
    /// spheres=35 planes=0 kernel=spheres-only precisions=float,double accel=none" or, above the
    /// crossover, "... accel=bvh8 nodes=N leaves=M".
    [[nodiscard]] std::string describe() const;

    /// Nearest hit per active lane. Inactive lanes get a miss and are not read.
    /// With `geometry`, the hit point and normal of each lane's winner are written too.
    template <class T>
    [[nodiscard]] Status intersect(const RayPacket<T>& rays, HitPacket<T>& hits,
                                   LaneMask active = kAllLanes,
                                   HitGeometry<T>* geometry = nullptr) const noexcept;
    /// Same for rays sharing one direction; per-object terms are computed once per packet.
    template <class T>
    [[nodiscard]] Status intersect(const CoherentPacket<T>& rays, HitPacket<T>& hits,
                                   LaneMask active = kAllLanes,
                                   HitGeometry<T>* geometry = nullptr) const noexcept;
    /// Any number of rays; `hits.size()` must equal `rays.size()`.
    template <class T>
    [[nodiscard]] Status intersect(std::span<const Ray<T>> rays, std::span<Hit<T>> hits) const noexcept;

    /// Nearest hit with a per-ray interval: a root counts only if tmin < t < tmax (§14).
    template <class T>
    [[nodiscard]] Status intersect(const RayPacket<T>& rays, const IntervalPacket<T>& intervals,
                                   HitPacket<T>& hits, LaneMask active = kAllLanes,
                                   HitGeometry<T>* geometry = nullptr) const noexcept;
    /// Stream with intervals; all three spans have the same length.
    template <class T>
    [[nodiscard]] Status intersect(std::span<const Ray<T>> rays, std::span<const Interval<T>> intervals,
                                   std::span<Hit<T>> hits) const noexcept;
    /// Stream read in place from the host's arrays (RayStream, HitStream).
    template <class T>
    [[nodiscard]] Status intersect(const RayStream<T>& rays, const HitStream<T>& hits) const noexcept;

    /// Occlusion (any hit): bit l of `occluded` is set iff active lane l hits some object with
    /// epsilon < t < +inf (or within its interval). Equals (nearest t < tmax) on every ray; the
    /// traversal stops once every active lane is occluded. Inactive lanes come back 0.
    template <class T>
    [[nodiscard]] Status occluded(const RayPacket<T>& rays, LaneMask& occluded,
                                  LaneMask active = kAllLanes) const noexcept;
    template <class T>
    [[nodiscard]] Status occluded(const RayPacket<T>& rays, const IntervalPacket<T>& intervals,
                                  LaneMask& occluded, LaneMask active = kAllLanes) const noexcept;
    /// Stream occlusion: occluded[i] = 1 or 0; the spans have the same length.
    template <class T>
    [[nodiscard]] Status occluded(std::span<const Ray<T>> rays, std::span<std::uint8_t> occluded) const noexcept;
    template <class T>
    [[nodiscard]] Status occluded(std::span<const Ray<T>> rays, std::span<const Interval<T>> intervals,
                                  std::span<std::uint8_t> occluded) const noexcept;
    /// Stream occlusion read in place: out[i] = 1 or 0 for i < rays.count.
    template <class T>
    [[nodiscard]] Status occluded(const RayStream<T>& rays, std::uint8_t* out) const noexcept;

    /// The acceleration structure actually built (`none` or `bvh`, never `automatic`).
    [[nodiscard]] Accel accel() const noexcept;
    /// Bytes held by the scene as built (SoA arrays, plane descriptions, palette, id map, BVH).
    /// Not counted: the copy of the sphere arrays in front-to-back order that the first binned
    /// orthographic render in a precision adds (6 values per sphere; docs/design.md §10).
    [[nodiscard]] std::size_t memory_bytes() const noexcept;

    struct Impl;  ///< SoA storage and dispatch table (kernel/src)
    [[nodiscard]] const Impl& impl() const noexcept { return *impl_; }

private:
    friend class SceneBuilder;
    explicit Scene(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
    std::shared_ptr<const Impl> impl_;
};

}  // namespace lanecast
