find_package(GTest REQUIRED)
include(GoogleTest)

# lanecast_add_test(<name> <sources>...): one GoogleTest program, every TEST registered with CTest.
function(lanecast_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lanecast::kernel lanecast::scalar_ref GTest::gtest_main lanecast::warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(kernel)
add_subdirectory(cli)
add_subdirectory(stiff)
add_subdirectory(degenerate)
add_subdirectory(bvh)
if(TARGET lanecast_python AND TARGET lanecast)
  add_subdirectory(python)
endif()
