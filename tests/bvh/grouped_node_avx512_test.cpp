// The grouped node test for AVX-512 (two rays a vector): grouped_node_check.hpp.
#include "grouped_node_check.hpp"

TEST(GroupedNode, Avx512KeepsWhatEachRaysOwnTestKeeps) {
    if (!__builtin_cpu_supports("avx512bw") || !__builtin_cpu_supports("avx512dq") || !__builtin_cpu_supports("avx512vl"))
        GTEST_SKIP() << "no AVX-512 (F, BW, DQ, VL) on this CPU";
    lctest_grouped::check_grouped<xsimd::avx512bw>(0x6A5, 20000);
}
