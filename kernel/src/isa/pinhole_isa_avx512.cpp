// Pinhole tile kernels compiled for avx512 (flags in kernel/CMakeLists.txt).
#include "render/pinhole/pinhole_kernel.hpp"

namespace lanecast::detail {
PinholeKernels pinhole_kernels_avx512() noexcept { return make_pinhole_kernels<xsimd::avx512bw>(); }
}  // namespace lanecast::detail
