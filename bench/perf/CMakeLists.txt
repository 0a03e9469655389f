# lanecast_bench: Google Benchmark program, kernel vs scalar_ref vs Embree 3 (docs/design.md §9).
# Its tables and figures: bench/plots.py.
if(NOT TARGET lanecast::scenefile)
  message(STATUS "lanecast_bench: lanecast::scenefile (scenefile/) is not built; skipping bench/perf")
  return()
endif()

if(embree_FOUND)
  set(lanecast_bench_embree embree_engine.cpp embree_scale.cpp)
else()
  message(STATUS "lanecast_bench: Embree 3 not found; building without the embree engine")
  set(lanecast_bench_embree embree_absent.cpp embree_scale_absent.cpp)
endif()

add_executable(lanecast_bench
  main.cpp
  bench_util.cpp
  bench_scenes.cpp
  reference_check.cpp
  reference_render.cpp
  render_engines.cpp
  render_benchmarks.cpp
  pinhole_benchmarks.cpp
  view_packets.cpp
  view_check.cpp
  view_benchmarks.cpp
  intersect_workloads.cpp
  intersect_engines.cpp
  intersect_benchmarks.cpp
  alloc_meter.cpp
  scale_workload.cpp
  scale_benchmarks.cpp
  visit_counts.cpp
  ${lanecast_bench_embree})
target_link_libraries(lanecast_bench PRIVATE
  lanecast::kernel lanecast::scalar_ref lanecast::scenefile benchmark::benchmark lanecast::warnings)
# The suites' accuracy bounds (one header shared with tests/kernel).
target_include_directories(lanecast_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/bounds)
# The visit counters instantiate the kernel's own BVH walks (kernel/src, header-only templates)
# with their counting flag, for AVX2 with the AVX2 kernel file's flags (kernel/isa.cmake).
find_package(xsimd REQUIRED)
set_source_files_properties(visit_counts.cpp PROPERTIES
  COMPILE_OPTIONS "${lanecast_isa_flags_avx2}"
  INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/kernel/src")
target_include_directories(lanecast_bench SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
find_package(OpenMP)
if(OpenMP_CXX_FOUND)
  target_link_libraries(lanecast_bench PRIVATE OpenMP::OpenMP_CXX)  # the reference renders' pixels
endif()
if(embree_FOUND)
  target_link_libraries(lanecast_bench PRIVATE embree)
endif()
