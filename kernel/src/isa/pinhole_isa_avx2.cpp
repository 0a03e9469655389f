// Pinhole tile kernels compiled for avx2 (flags in kernel/CMakeLists.txt).
#include "render/pinhole/pinhole_kernel.hpp"

namespace lanecast::detail {
PinholeKernels pinhole_kernels_avx2() noexcept { return make_pinhole_kernels<xsimd::avx2>(); }
}  // namespace lanecast::detail
