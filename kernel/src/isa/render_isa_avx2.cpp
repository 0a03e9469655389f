// Render kernels compiled for avx2 (flags in kernel/CMakeLists.txt): the pinhole tile kernels and
// the culled-region kernels of both cameras.
#include "render/cull/cull_walk.hpp"
#include "render/pinhole/pinhole_kernel.hpp"
#include "render/render_kernels.hpp"

namespace lanecast::detail {
RenderKernels render_kernels_avx2() noexcept { return {make_pinhole_kernels<xsimd::avx2>(), make_cull_kernels<xsimd::avx2>()}; }
}  // namespace lanecast::detail
