lanecast_add_test(degenerate_test degenerate_test.cpp)
target_link_libraries(degenerate_test PRIVATE lanecast::scenefile)

# Volume checks (bitwise at 10^5 and 10^6 spheres): ~1 min in Release, labelled `heavy` so that
# the asan test preset can leave them out.
add_executable(volume_test volume_test.cpp)
target_link_libraries(volume_test PRIVATE lanecast::kernel lanecast::scenefile GTest::gtest_main lanecast::warnings)
gtest_discover_tests(volume_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS heavy TIMEOUT 900)
