// Double kernels for SSE4.2 (2 lanes). Compiled with -msse4.2 only.
#include "isa/isa_table.hpp"

namespace lanecast::detail {
KernelsFor<double> kernels_sse42_f64() noexcept { return make_kernels<double, xsimd::sse4_2, xsimd::sse4_2>(); }
}  // namespace lanecast::detail
