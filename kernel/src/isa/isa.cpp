// CPU feature detection, the ISAs this build compiled (LANECAST_ISAS) and the LANECAST_ISA
// override.
#include "isa/compiled_isas.hpp"
#include "scene/scene_impl.hpp"

#include <cstdlib>
#include <string>

namespace lanecast {

const char* to_string(Isa isa) noexcept {
    switch (isa) {
        case Isa::best: return "best";
        case Isa::sse4_2: return "sse4.2";
        case Isa::avx2: return "avx2";
        case Isa::avx512: return "avx512";
    }
    return "?";
}

namespace {
// Exactly the features each ISA file is compiled with (kernel/CMakeLists.txt).
bool cpu_has(Isa isa) noexcept {
    __builtin_cpu_init();
    switch (isa) {
        case Isa::sse4_2: return __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("popcnt");
        case Isa::avx2: return cpu_has(Isa::sse4_2) && __builtin_cpu_supports("avx2");
        case Isa::avx512:
            return cpu_has(Isa::avx2) && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                   __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
        case Isa::best: return true;
    }
    return false;
}

constexpr bool compiled(Isa isa) noexcept {
    return isa == Isa::sse4_2 ? detail::kCompiledSse42 : isa == Isa::avx2 ? detail::kCompiledAvx2
                                                                          : isa == Isa::avx512 && detail::kCompiledAvx512;
}
}  // namespace

std::vector<Isa> compiled_isas() {
    std::vector<Isa> out;
    for (Isa i : {Isa::sse4_2, Isa::avx2, Isa::avx512})
        if (compiled(i)) out.push_back(i);
    return out;
}

std::vector<Isa> supported_isas() {
    std::vector<Isa> out;
    for (Isa i : {Isa::sse4_2, Isa::avx2, Isa::avx512})
        if (compiled(i) && cpu_has(i)) out.push_back(i);
    return out;
}

namespace detail {

Expected<Isa> resolve_isa(Isa requested) {
    if (requested == Isa::best) {
        if (const char* env = std::getenv("LANECAST_ISA"); env != nullptr && *env != '\0') {
            const std::string v = env;
            if (v == "sse4.2") requested = Isa::sse4_2;
            else if (v == "avx2") requested = Isa::avx2;
            else if (v == "avx512") requested = Isa::avx512;
            else return Expected<Isa>::failure(ErrorCode::unsupported_isa, "LANECAST_ISA: unknown ISA \"" + v + "\" (sse4.2, avx2 or avx512)");
        } else {
            const std::vector<Isa> all = supported_isas();
            if (!cpu_has(Isa::sse4_2))
                return Expected<Isa>::failure(ErrorCode::unsupported_isa, "this CPU lacks SSE4.2, the least lanecast needs");
            if (all.empty())
                return Expected<Isa>::failure(ErrorCode::unsupported_isa, std::string("this CPU runs none of the ISAs compiled into this build (") +
                                                                              kCompiledIsas + ")");
            return all.back();
        }
    }
    if (!compiled(requested))
        return Expected<Isa>::failure(ErrorCode::unsupported_isa, std::string("ISA ") + to_string(requested) +
                                                                      " is not compiled into this build (LANECAST_ISAS: " + kCompiledIsas + ")");
    if (!cpu_has(requested))
        return Expected<Isa>::failure(ErrorCode::unsupported_isa, std::string("ISA ") + to_string(requested) + " is not supported by this CPU");
    return requested;
}

// Precondition: the ISA was resolved (compiled and run by this CPU). A table not compiled is
// named only in a discarded branch, which needs no definition.
KernelSet kernels_for_isa(Isa isa) noexcept {
    if constexpr (kCompiledAvx512)
        if (isa == Isa::avx512) return {kernels_avx512_f32(), kernels_avx512_f64()};
    if constexpr (kCompiledAvx2)
        if (isa == Isa::avx2) return {kernels_avx2_f32(), kernels_avx2_f64()};
    if constexpr (kCompiledSse42) return {kernels_sse42_f32(), kernels_sse42_f64()};
    std::abort();  // unreachable: a resolved ISA is compiled
}

}  // namespace detail
}  // namespace lanecast
