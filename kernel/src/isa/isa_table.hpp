#pragma once
// Fills a KernelSet for one ISA: every variant of every entry kernel. `PA` is the arch of the
// 8-ray packet API for T, `WA` the widest arch (streams and tiles).
#include "isa/kernel_set.hpp"
#include "query/stream_kernels.hpp"
#include "render/tile_kernel.hpp"

#include <utility>

namespace lanecast::detail {
// Internal linkage: each ISA file gets its own copy, never merged with another ISA's.
namespace {

template <class T, class PA, class WA, unsigned... F>
KernelsFor<T> make_kernels(std::integer_sequence<unsigned, F...>) noexcept {
    KernelsFor<T> k{};
    ((k.packet[F] = &packet_kernel<T, PA, F, RayPacket<T>>), ...);
    ((k.coherent[F] = &packet_kernel<T, PA, F, CoherentPacket<T>>), ...);
    ((k.stream[F] = &stream_kernel<T, WA, F>), ...);
    ((k.occluded[F] = &occluded_kernel<T, PA, F>), ...);
    ((k.occluded_stream[F] = &occluded_stream_kernel<T, WA, F>), ...);
    k.ortho_tile[0][0] = &ortho_tile_kernel<T, WA, false, false>;
    k.ortho_tile[0][1] = &ortho_tile_kernel<T, WA, false, true>;
    k.ortho_tile[1][0] = &ortho_tile_kernel<T, WA, true, false>;
    k.ortho_tile[1][1] = &ortho_tile_kernel<T, WA, true, true>;
    k.lanes = Simd<T, WA>::W;
    return k;
}

template <class T, class PA, class WA>
KernelsFor<T> make_kernels() noexcept {
    return make_kernels<T, PA, WA>(std::make_integer_sequence<unsigned, kVariantCount>{});
}

}  // namespace
}  // namespace lanecast::detail
