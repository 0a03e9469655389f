# examples/: the scene-file library (used by the tool, tests and benchmarks), the `lanecast`
# tool, and the built-in scenes. examples/host/ is a standalone project built against an
# installed lanecast (see its CMakeLists.txt); it is deliberately not added here.
add_subdirectory(scenefile)
if(LANECAST_BUILD_EXAMPLES OR LANECAST_BUILD_TESTS)
  add_subdirectory(lanecast)
endif()
