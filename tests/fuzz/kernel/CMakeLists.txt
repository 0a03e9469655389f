# The kernel's differential check (decode a case, ask every query, compare builds, contract and
# long double reference): shared by the fuzzer (tests/fuzz) and its regression suite
# (tests/fuzz/regressions).
add_library(lanecast_kernel_diff STATIC kernel_case.cpp kernel_queries.cpp kernel_contract.cpp kernel_reference.cpp kernel_diff.cpp
  kernel_case_print.cpp)
target_include_directories(lanecast_kernel_diff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/bounds)
target_link_libraries(lanecast_kernel_diff PUBLIC lanecast::kernel lanecast::scalar_ref PRIVATE lanecast::warnings)
add_executable(print_kernel_case print_case_main.cpp)
target_link_libraries(print_kernel_case PRIVATE lanecast_kernel_diff lanecast::warnings)
