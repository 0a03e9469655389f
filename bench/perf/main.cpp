// lanecast_bench: the kernel against the scalar reference and Embree 3 (docs/design.md §9).
// Every engine is registered with the same workloads, so each speed-up is a ratio within one run;
// every engine's answers are checked against the reference once, before it is timed, and any
// failed check makes the program exit with status 1 (after the remaining benchmarks ran).
#include "bench_util.hpp"
#include "benchmarks.hpp"
#include "embree_engine.hpp"

#include <benchmark/benchmark.h>
#include <lanecast/version.hpp>

#include <cstdio>
#include <cstdlib>
#include <string_view>

#include <unistd.h>

int main(int argc, char** argv) {
    if (argc == 2 && std::string_view(argv[1]) == "--version") return std::puts(lanecast::version_text().c_str()) < 0;
    // OpenMP workers that sleep between renders take ~1 ms to wake on this kind of VM, more
    // than a whole 2-thread render. libgomp reads its wait policy when it is loaded, so unless
    // the caller chose one, run again with spinning workers (README, Performance).
    if (std::getenv("OMP_WAIT_POLICY") == nullptr) {
        setenv("OMP_WAIT_POLICY", "active", 1);
        execv("/proc/self/exe", argv);
        std::perror("lanecast_bench: re-exec with OMP_WAIT_POLICY=active failed; continuing");
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    if (!lanecast::bench::embree_available())
        std::fprintf(stderr, "lanecast_bench: built without Embree 3: no embree rows\n");
    lanecast::bench::register_render_benchmarks();
    lanecast::bench::register_pinhole_benchmarks();
    lanecast::bench::register_view_benchmarks();
    lanecast::bench::register_intersect_benchmarks();
    lanecast::bench::register_render_sweep();
    lanecast::bench::register_intersect_sweep();
    lanecast::bench::register_scale_benchmarks();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    if (const int failed = lanecast::bench::failed_checks(); failed > 0) {
        std::fprintf(stderr, "lanecast_bench: %d reference check(s) failed\n", failed);
        return 1;
    }
    return 0;
}
