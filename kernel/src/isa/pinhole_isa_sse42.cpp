// Pinhole tile kernels compiled for sse42 (flags in kernel/CMakeLists.txt).
#include "render/pinhole/pinhole_kernel.hpp"

namespace lanecast::detail {
PinholeKernels pinhole_kernels_sse42() noexcept { return make_pinhole_kernels<xsimd::sse4_2>(); }
}  // namespace lanecast::detail
