// Render kernels compiled for avx512 (flags in kernel/CMakeLists.txt): the pinhole tile kernels and
// the culled-region kernels of both cameras.
#include "render/cull/cull_walk.hpp"
#include "render/pinhole/pinhole_kernel.hpp"
#include "render/render_kernels.hpp"

namespace lanecast::detail {
RenderKernels render_kernels_avx512() noexcept { return {make_pinhole_kernels<xsimd::avx512bw>(), make_cull_kernels<xsimd::avx512bw>()}; }
}  // namespace lanecast::detail
