#pragma once
// What a built scene holds: the descriptions (double, id order), the hot SoA arrays in float
// and double (colours kept apart), and the kernels chosen for it at build time.
#include "aligned_vector.hpp"
#include "bvh.hpp"
#include "kernel_set.hpp"

#include <lanecast/scene.hpp>

namespace lanecast {

namespace detail {

/// One precision's hot arrays. Spheres: cx cy cz r r² id; planes: px py pz nx ny nz id.
template <class T>
struct SoaArrays {
    AlignedVector<T> cx, cy, cz, r, r2, sid;
    AlignedVector<T> px, py, pz, nx, ny, nz, pid;
    SceneView<T> view{};  ///< pointers into the arrays above (set once, at build)
};

}  // namespace detail

struct Scene::Impl {
    /// Object id → kind and index, 4 bytes per object: bit 31 set = plane, the low bits index
    /// sphere_desc or plane_desc (each kind in id order).
    std::vector<std::uint32_t> slot;
    std::vector<SphereDesc> sphere_desc;
    std::vector<PlaneDesc> plane_desc;  ///< normals normalized
    [[nodiscard]] std::size_t size() const noexcept { return slot.size(); }
    [[nodiscard]] bool is_sphere(std::size_t id) const noexcept { return (slot[id] >> 31) == 0; }
    [[nodiscard]] const SphereDesc& sphere(std::size_t id) const noexcept { return sphere_desc[slot[id] & 0x7FFFFFFFu]; }
    [[nodiscard]] const PlaneDesc& plane(std::size_t id) const noexcept { return plane_desc[slot[id] & 0x7FFFFFFFu]; }
    std::vector<Color> palette;   ///< [0] background, [id + 1] object id's colour
    /// The palette's display bytes for gamma 1 and max-to-one (4 per entry, the 4th padding):
    /// the common display, mapped once per scene rather than once per render.
    std::vector<std::uint8_t> palette8;
    std::size_t spheres = 0, planes = 0;
    Color background{};
    double epsilon = 1e-6;
    Quadratic quadratic = Quadratic::stable;
    Isa isa = Isa::sse4_2;
    bool has_float = false, has_double = false;
    unsigned variant = 0;  ///< detail::Feature bits
    detail::KernelSet kernels{};
    Accel accel = Accel::none;  ///< none or bvh (then the sphere SoA arrays are in leaf order)
    detail::Bvh bvh;
    detail::SoaArrays<float> f32;
    detail::SoaArrays<double> f64;

    template <class T>
    const detail::SoaArrays<T>& soa() const noexcept {
        if constexpr (sizeof(T) == sizeof(float)) return f32; else return f64;
    }
    template <class T>
    const detail::KernelsFor<T>& kernels_for() const noexcept {
        if constexpr (sizeof(T) == sizeof(float)) return kernels.f32; else return kernels.f64;
    }
    template <class T>
    bool supports() const noexcept {
        if constexpr (sizeof(T) == sizeof(float)) return has_float; else return has_double;
    }
};

namespace detail {
/// Resolves `requested` (honouring LANECAST_ISA for Isa::best) to an ISA this CPU runs,
/// or fails with a message.
Expected<Isa> resolve_isa(Isa requested);
KernelSet kernels_for_isa(Isa isa) noexcept;
}  // namespace detail

}  // namespace lanecast
