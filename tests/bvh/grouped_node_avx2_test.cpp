// The grouped node test for AVX2 (one ray a vector): grouped_node_check.hpp.
#include "grouped_node_check.hpp"

TEST(GroupedNode, Avx2KeepsWhatEachRaysOwnTestKeeps) {
    if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2 on this CPU";
    lctest_grouped::check_grouped<xsimd::avx2>(0x6A2, 20000);
}
