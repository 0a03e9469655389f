# Regression tests of the kernel's differential fuzzer (tests/fuzz/fuzz_kernel_diff.cpp): every
# seed of its corpus replayed through the same checks, and each failure the fuzzer found as a
# named case with exact expectations.
if(NOT TARGET lanecast_kernel_diff)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz/kernel ${CMAKE_CURRENT_BINARY_DIR}/kernel_diff)
endif()
lanecast_add_test(fuzz_regressions_test corpus_replay_test.cpp bvh_infinite_box_test.cpp
  rescaled_interval_test.cpp)
target_link_libraries(fuzz_regressions_test PRIVATE lanecast_kernel_diff)
target_compile_definitions(fuzz_regressions_test PRIVATE LANECAST_KERNEL_CORPUS="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/kernel")
