find_package(GTest REQUIRED)
include(GoogleTest)

# Test programs are glue around the libraries they test (the kernel keeps its own optimization
# level in liblanecast): in the optimized builds they compile at -O1, which halves their compile
# time (kernel_semantics_test under ASan+UBSan: 81 s of CPU at -O2, 44 s at -O1). Debug keeps -O0.
set(lanecast_test_optimization $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)

# lanecast_add_test(<name> <sources>...): one GoogleTest program, every TEST registered with CTest.
function(lanecast_add_test name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${LANECAST_UNITY_BUILD})
  target_compile_options(${name} PRIVATE ${lanecast_test_optimization})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_link_libraries(${name} PRIVATE lanecast::kernel lanecast::scalar_ref GTest::gtest_main lanecast::warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# The suites to build (tests/ subdirectories). Not cached, so a new suite here reaches every
# build directory; the tsan preset passes -DLANECAST_TEST_SUITES=concurrency (short CI).
if(NOT LANECAST_TEST_SUITES)
  set(LANECAST_TEST_SUITES kernel cli stiff degenerate bvh concurrency fuzz/regressions python)
endif()
foreach(suite IN LISTS LANECAST_TEST_SUITES)
  if(suite STREQUAL "python" AND NOT (TARGET lanecast_python AND TARGET lanecast))
    continue()
  endif()
  add_subdirectory(${suite})
endforeach()
add_subdirectory(schema)
