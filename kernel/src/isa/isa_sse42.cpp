// Kernels for SSE4.2 (4 float / 2 double lanes). Compiled with -msse4.2 only.
#include "isa/isa_table.hpp"

namespace lanecast::detail {
KernelSet kernels_sse42() noexcept {
    return {make_kernels<float, xsimd::sse4_2, xsimd::sse4_2>(), make_kernels<double, xsimd::sse4_2, xsimd::sse4_2>()};
}
}  // namespace lanecast::detail
