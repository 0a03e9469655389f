// Float kernels for AVX-512 (16 lanes). An 8-ray packet fills half a zmm (same cost per
// instruction as ymm); streams and render tiles use all 16 lanes. One file per precision:
// each instantiates every variant, and the two compile in parallel.
#include "isa/isa_table.hpp"

namespace lanecast::detail {
KernelsFor<float> kernels_avx512_f32() noexcept { return make_kernels<float, xsimd::avx512bw, xsimd::avx512bw>(); }
}  // namespace lanecast::detail
