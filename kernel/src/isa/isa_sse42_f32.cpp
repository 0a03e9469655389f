// Float kernels for SSE4.2 (4 lanes). Compiled with -msse4.2 only. One file per precision:
// each instantiates every variant, and the two compile in parallel.
#include "isa/isa_table.hpp"

namespace lanecast::detail {
KernelsFor<float> kernels_sse42_f32() noexcept { return make_kernels<float, xsimd::sse4_2, xsimd::sse4_2>(); }
}  // namespace lanecast::detail
