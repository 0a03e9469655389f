find_package(GTest REQUIRED)
include(GoogleTest)

# lanecast_add_test(<name> <sources>...): one GoogleTest program, every TEST registered with CTest.
function(lanecast_add_test name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${LANECAST_UNITY_BUILD})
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
