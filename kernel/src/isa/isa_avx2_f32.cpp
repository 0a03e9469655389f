// Float kernels for AVX2 (8 lanes). Compiled with -mavx2; no FMA is emitted
// (-ffp-contract=off), so results equal the other ISAs' bit for bit. One file per precision:
// each instantiates every variant, and the two compile in parallel.
#include "isa/isa_table.hpp"

namespace lanecast::detail {
KernelsFor<float> kernels_avx2_f32() noexcept { return make_kernels<float, xsimd::avx2, xsimd::avx2>(); }
}  // namespace lanecast::detail
