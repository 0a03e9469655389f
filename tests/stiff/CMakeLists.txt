# Stiff-case suite (docs/design.md §8). The case families, quad reference and metrics are
# lanecast::numerics (top-level numerics/, added by the top-level CMakeLists).

lanecast_add_test(stiff_test
  stiff_cache.cpp
  stiff_bounds.cpp
  case_runner.cpp
  family_matrix_test.cpp
  far_small_test.cpp
  huge_near_test.cpp
  overflow_test.cpp
  nonfinite_lanes_test.cpp
  named_cases_test.cpp
  verdict_test.cpp
  long_direction_test.cpp)
target_link_libraries(stiff_test PRIVATE lanecast::numerics)
target_include_directories(stiff_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../bounds)
