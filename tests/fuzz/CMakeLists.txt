# libFuzzer targets for the two parsers that take untrusted text (scene JSON, rays CSV) and the
# kernel's differential fuzzer (fuzz_kernel_diff). Built by the `fuzz` preset (clang); .ci/test
# runs each for a bounded time on a copy of the checked-in seed corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LANECAST_BUILD_FUZZERS needs clang (libFuzzer)")
endif()
# Answers are checked with the benchmarks' reference check (one source, the suites' bounds).
foreach(target fuzz_scene_json fuzz_rays_csv)
  add_executable(${target} ${target}.cpp ${PROJECT_SOURCE_DIR}/bench/perf/reference_check.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/bench/perf ${PROJECT_SOURCE_DIR}/tests/bounds)
  target_link_libraries(${target} PRIVATE lanecast::scenefile lanecast::kernel lanecast::scalar_ref lanecast::warnings)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

if(NOT TARGET lanecast_kernel_diff)
  add_subdirectory(kernel)
endif()
add_executable(fuzz_kernel_diff fuzz_kernel_diff.cpp)
target_link_libraries(fuzz_kernel_diff PRIVATE lanecast_kernel_diff lanecast::warnings)
target_compile_options(fuzz_kernel_diff PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_kernel_diff PRIVATE -fsanitize=fuzzer)
