// Kernels for AVX2 (8 float / 4 double lanes). Compiled with -mavx2; no FMA is emitted
// (-ffp-contract=off), so results equal the other ISAs' bit for bit.
#include "isa/isa_table.hpp"

namespace lanecast::detail {
KernelSet kernels_avx2() noexcept {
    return {make_kernels<float, xsimd::avx2, xsimd::avx2>(), make_kernels<double, xsimd::avx2, xsimd::avx2>()};
}
}  // namespace lanecast::detail
