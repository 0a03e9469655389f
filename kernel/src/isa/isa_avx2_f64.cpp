// Double kernels for AVX2 (4 lanes). Compiled with -mavx2; no FMA (-ffp-contract=off).
#include "isa/isa_table.hpp"

namespace lanecast::detail {
KernelsFor<double> kernels_avx2_f64() noexcept { return make_kernels<double, xsimd::avx2, xsimd::avx2>(); }
}  // namespace lanecast::detail
