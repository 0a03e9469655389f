// print_kernel_case FILE...: each fuzz input as its decoded case (kernel_case_print.hpp) and
// the differential check's verdict, for turning a crash into a regression test.
#include "kernel_case_print.hpp"
#include "kernel_diff.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        std::ifstream in(argv[i], std::ios::binary);
        const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const auto c = lanecast_fuzz::decode_case(bytes);
        std::printf("%s:\n%s", argv[i], lanecast_fuzz::print_case(c).c_str());
        std::fflush(stdout);
        const std::string verdict = lanecast_fuzz::run_case(c);
        std::printf("%s\n", verdict.empty() ? "passes" : verdict.c_str());
    }
}
