// Double kernels for AVX-512 (8 lanes).
#include "isa/isa_table.hpp"

namespace lanecast::detail {
KernelsFor<double> kernels_avx512_f64() noexcept { return make_kernels<double, xsimd::avx512bw, xsimd::avx512bw>(); }
}  // namespace lanecast::detail
