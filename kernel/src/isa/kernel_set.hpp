#pragma once
// The table of kernels one ISA provides. Each isa_*.cpp fills one precision's half; the scene picks the entries
// for its variant (what it holds, which formulation) once, at build time.
#include "common/variant.hpp"
#include "render/ortho/ortho_tile.hpp"
#include "scene/scene_view.hpp"

#include <lanecast/packet.hpp>

namespace lanecast::detail {

// Interval pointers may be null: (epsilon, +inf) for every lane.
template <class T>
using PacketFn = void (*)(const SceneView<T>&, const RayPacket<T>&, const IntervalPacket<T>*, HitPacket<T>&, LaneMask);
template <class T>
using CoherentFn = void (*)(const SceneView<T>&, const CoherentPacket<T>&, const IntervalPacket<T>*, HitPacket<T>&,
                            LaneMask);
template <class T>
using StreamFn = void (*)(const SceneView<T>&, const RayStream<T>&, const HitStream<T>&);
template <class T>
using OccludedFn = LaneMask (*)(const SceneView<T>&, const RayPacket<T>&, const IntervalPacket<T>*, LaneMask);
template <class T>
using OccludedStreamFn = void (*)(const SceneView<T>&, const RayStream<T>&, std::uint8_t*);
template <class T>
using TileFn = void (*)(const OrthoTile<T>&);

template <class T>
struct KernelsFor {
    PacketFn<T> packet[kVariantCount];
    CoherentFn<T> coherent[kVariantCount];
    StreamFn<T> stream[kVariantCount];
    OccludedFn<T> occluded[kVariantCount];
    OccludedStreamFn<T> occluded_stream[kVariantCount];
    /// Orthographic rays d = (0, 0, −1), stable formulation, spheres in the tile's order.
    TileFn<T> ortho_tile[2][2];  ///< [has planes][binned]
    int lanes;                ///< rays per vector in the tile kernel
};

struct KernelSet {
    KernelsFor<float> f32;
    KernelsFor<double> f64;
};

/// One ISA's kernels for one precision, each in its own file (isa_<isa>_<f32|f64>.cpp).
KernelsFor<float> kernels_sse42_f32() noexcept;
KernelsFor<double> kernels_sse42_f64() noexcept;
KernelsFor<float> kernels_avx2_f32() noexcept;
KernelsFor<double> kernels_avx2_f64() noexcept;
KernelsFor<float> kernels_avx512_f32() noexcept;
KernelsFor<double> kernels_avx512_f64() noexcept;

}  // namespace lanecast::detail
