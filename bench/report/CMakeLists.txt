# lanecast_error_report: error against run time for every variant (docs/design.md §8).
# The families, quad reference and metrics are lanecast::numerics (top-level numerics/),
# shared with tests/stiff.

find_package(CLI11 REQUIRED)
add_executable(lanecast_error_report
  main.cpp
  variants.cpp
  timing.cpp
  tables.cpp)
target_link_libraries(lanecast_error_report PRIVATE lanecast::numerics lanecast::scenefile CLI11::CLI11 lanecast::warnings)
