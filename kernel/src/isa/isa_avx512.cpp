// Kernels for AVX-512 (16 float / 8 double lanes). An 8-ray float packet fills half a zmm
// (same cost per instruction as ymm); streams and render tiles use all 16 lanes.
#include "isa/isa_table.hpp"

namespace lanecast::detail {
KernelSet kernels_avx512() noexcept {
    return {make_kernels<float, xsimd::avx512bw, xsimd::avx512bw>(),
            make_kernels<double, xsimd::avx512bw, xsimd::avx512bw>()};
}
}  // namespace lanecast::detail
