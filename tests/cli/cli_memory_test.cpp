// `cast` streams: its peak resident memory does not grow with the number of rays
// (docs/design.md §15; issue: a 10^7-ray cast stays under 100 MB). The rays are generated
// into a pipe and the answers checked line by line as they come out of another pipe.
#include "sanitized.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

// Under a sanitizer, shadow memory: absolute sizes mean nothing, growth still does.
using lctest::kSanitized;

/// Ray i hits fig3-18's sphere (t = 15) or misses it, by a pseudo-random bit of i.
bool hits(std::uint64_t i) { return ((i * 0x9E3779B97F4A7C15ULL) >> 63) != 0; }

struct CastRun {
    int status = -1;
    long max_rss_kb = 0;
    std::uint64_t lines = 0;
    std::uint64_t wrong = 0;  ///< output lines that differ from the expected answer
};

/// Runs `lanecast cast --scene fig3-18-red-sphere --rays -` on `count` generated rays.
CastRun cast_generated(std::uint64_t count) {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) return {};
    const pid_t child = fork();
    if (child == 0) {
        if (kSanitized) {
            // ASan keeps freed blocks in a quarantine of up to 256 MB, so the tool's RSS would grow
            // with the bytes it has ever freed; without the quarantine it measures what is held.
            const char* base = std::getenv("ASAN_OPTIONS");
            const std::string opts = std::string(base != nullptr ? base : "") +
                                     ":quarantine_size_mb=0:thread_local_quarantine_size_kb=0";
            setenv("ASAN_OPTIONS", opts.c_str(), 1);
        }
        dup2(in[0], 0), dup2(out[1], 1);
        close(in[0]), close(in[1]), close(out[0]), close(out[1]);
        execl(LANECAST_EXE, LANECAST_EXE, "cast", "--scene", "fig3-18-red-sphere", "--rays", "-", nullptr);
        _exit(127);
    }
    close(in[0]), close(out[1]);
    std::thread writer([&] {
        std::FILE* f = fdopen(in[1], "w");
        for (std::uint64_t i = 0; i < count; ++i) std::fputs(hits(i) ? "0,0,100,0,0,-1\n" : "300,0,100,0,0,-1\n", f);
        std::fclose(f);
    });
    CastRun r;
    std::FILE* f = fdopen(out[0], "r");
    char line[64];
    while (std::fgets(line, sizeof line, f) != nullptr) {
        const std::string expected = hits(r.lines) ? "0,15\n" : "-1,inf\n";
        r.wrong += expected != line ? 1 : 0;
        ++r.lines;
    }
    std::fclose(f);
    writer.join();
    int status = 0;
    rusage usage{};
    if (wait4(child, &status, 0, &usage) == child && WIFEXITED(status)) r.status = WEXITSTATUS(status);
    r.max_rss_kb = usage.ru_maxrss;
    return r;
}

TEST(CliMemory, CastMemoryIsBoundedWhateverTheRayCount) {
    const std::uint64_t large = kSanitized ? 1000000 : 10000000, small = large / 10;
    const CastRun a = cast_generated(small);
    ASSERT_EQ(a.status, 0);
    EXPECT_EQ(a.lines, small);
    EXPECT_EQ(a.wrong, 0u);
    const CastRun b = cast_generated(large);
    ASSERT_EQ(b.status, 0);
    EXPECT_EQ(b.lines, large);
    EXPECT_EQ(b.wrong, 0u);
    std::printf("max RSS: %llu rays %ld KB, %llu rays %ld KB\n", static_cast<unsigned long long>(small), a.max_rss_kb,
                static_cast<unsigned long long>(large), b.max_rss_kb);
    // Holding the rays (48 bytes each as doubles) would add > 40 MB between 10^5 and 10^6 rays
    // and > 400 MB between 10^6 and 10^7.
    EXPECT_LT(b.max_rss_kb, a.max_rss_kb + 16 * 1024);
    if (!kSanitized) {
        EXPECT_LT(b.max_rss_kb, 100 * 1024);
    }
}

}  // namespace
