#pragma once
// The render kernels each ISA provides besides its KernelSet (docs/design.md §10, §13): the
// pinhole tile kernels and the culled-region kernels of both cameras, one table per ISA
// (isa/render_isa_<isa>.cpp).
#include "render/cull/cull_view.hpp"
#include "render/pinhole/pinhole_tile.hpp"

#include <lanecast/scene.hpp>

namespace lanecast::detail {

struct RenderKernels {
    PinholeKernels pinhole;
    CullKernels cull;
};

RenderKernels render_kernels_sse42() noexcept;
RenderKernels render_kernels_avx2() noexcept;
RenderKernels render_kernels_avx512() noexcept;

/// The table of `isa`, a resolved ISA (compiled, and run by this CPU), filled on first use.
/// Only that ISA's table is ever filled: the filling code is compiled for its ISA too, so
/// AVX-512's would fault on an AVX2 machine.
[[nodiscard]] const RenderKernels& render_kernels(Isa isa) noexcept;

}  // namespace lanecast::detail
