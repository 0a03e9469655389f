#include "isa/compiled_isas.hpp"
#include "render/render_kernels.hpp"

#include <cstdlib>

namespace lanecast::detail {

// A table not compiled (LANECAST_ISAS) is named only in a discarded branch.
const RenderKernels& render_kernels(Isa isa) noexcept {
    if constexpr (kCompiledAvx512)
        if (isa == Isa::avx512) {
            static const RenderKernels k = render_kernels_avx512();
            return k;
        }
    if constexpr (kCompiledAvx2)
        if (isa == Isa::avx2) {
            static const RenderKernels k = render_kernels_avx2();
            return k;
        }
    if constexpr (kCompiledSse42) {
        static const RenderKernels k = render_kernels_sse42();
        return k;
    }
    std::abort();  // unreachable: a resolved ISA is compiled
}

}  // namespace lanecast::detail
