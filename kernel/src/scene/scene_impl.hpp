#pragma once
// What a built scene holds: the descriptions (double, id order), the hot SoA arrays in float
// and double (colours kept apart), and the kernels chosen for it at build time.
#include "common/aligned_vector.hpp"
#include "bvh/bvh.hpp"
#include "isa/kernel_set.hpp"
#include "render/ortho/ortho_order.hpp"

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
    /// plane_desc (planes in id order) or, for a sphere, its position in the SoA arrays (id
    /// order, or the BVH's leaf order).
    std::vector<std::uint32_t> slot;
    std::vector<PlaneDesc> plane_desc;  ///< normals normalized
    [[nodiscard]] std::size_t size() const noexcept { return slot.size(); }
    [[nodiscard]] bool is_sphere(std::size_t id) const noexcept { return (slot[id] >> 31) == 0; }
    /// Sphere `id` as stored: no separate copy of the descriptions is kept (it would be 56 of a
    /// float-only scene's bytes per sphere), so the geometry is read back from the double SoA
    /// arrays, which hold it exactly, or, in a float-only scene, from the float ones.
    [[nodiscard]] SphereDesc sphere(std::size_t id) const noexcept {
        const std::size_t k = slot[id];
        SphereDesc s;
        if (has_double) s.center = {f64.cx[k], f64.cy[k], f64.cz[k]}, s.radius = f64.r[k];
        else s.center = {f32.cx[k], f32.cy[k], f32.cz[k]}, s.radius = f32.r[k];
        s.color = palette[id + 1];
        return s;
    }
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
    bool accel_forced = false;  ///< the host asked for Accel::bvh: renders walk the tree at any size
    detail::Bvh bvh;
    detail::SoaArrays<float> f32;
    detail::SoaArrays<double> f64;
    /// Orthographic binning's front-to-back sphere order, built on the first binned render.
    detail::OrthoOrder ortho_order;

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
