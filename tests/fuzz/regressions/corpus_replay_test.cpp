// Every seed of the kernel fuzzer's corpus (tests/fuzz/corpus/kernel) passes the fuzzer's own
// checks (lanecast_fuzz::run_case) in an ordinary build, so the corpus keeps meaning something
// without clang or libFuzzer, and the checks themselves are exercised by every test preset.
#include "kernel_diff.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace {

TEST(KernelFuzzCorpus, EverySeedPasses) {
    int seeds = 0;
    for (const auto& entry : std::filesystem::directory_iterator(LANECAST_KERNEL_CORPUS)) {
        std::ifstream in(entry.path(), std::ios::binary);
        const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_EQ(lanecast_fuzz::run_case(lanecast_fuzz::decode_case(bytes)), "") << entry.path();
        ++seeds;
    }
    EXPECT_GE(seeds, 24) << "the corpus lost its seeds";
}

}  // namespace
