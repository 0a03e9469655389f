// The kernel's differential fuzzer (docs/design.md §17): bytes → a small scene and rays
// (lanecast_fuzz::decode_case); every build (brute force, BVH, automatic; every ISA) and every
// query form must agree bit for bit, keep the contract, and match scalar_ref in long double
// outside the ambiguity bands (lanecast_fuzz::run_case). A failure prints one line and aborts.
#include "kernel/kernel_diff.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string why = lanecast_fuzz::run_case(lanecast_fuzz::decode_case({data, size}));
    if (why.empty()) return 0;
    std::fprintf(stderr, "fuzz_kernel_diff: %s\n", why.c_str());
    std::abort();
}
