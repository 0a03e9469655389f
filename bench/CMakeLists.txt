find_package(benchmark REQUIRED)
find_package(embree 3 QUIET)

add_subdirectory(perf)    # lanecast_bench: Google Benchmark, kernel vs scalar_ref vs Embree
add_subdirectory(report)  # lanecast_error_report: error against run time, per variant
