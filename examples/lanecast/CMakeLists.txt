find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_executable(lanecast
  main.cpp
  last_resort.cpp
  choices.cpp
  common_options.cpp
  render_command.cpp
  render_view.cpp
  render_hits.cpp
  camera_options.cpp
  cast_command.cpp
  cast_kernel.cpp
  cast_csv.cpp
  cast_npy.cpp
  cast_answers.cpp
  formats.cpp
  progress.cpp
  render_progress.cpp
  scenes_command.cpp)
target_link_libraries(lanecast PRIVATE lanecast::scenefile lanecast::kernel CLI11::CLI11 Threads::Threads
  lanecast::warnings)
set_target_properties(lanecast PROPERTIES UNITY_BUILD ${LANECAST_UNITY_BUILD})  # CLI11 once per unit

if(LANECAST_BUILD_EXAMPLES)
  include(GNUInstallDirs)
  # Finds an installed shared liblanecast next to it: <prefix>/bin/../lib (docs/design.md §15).
  set_target_properties(lanecast PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  install(TARGETS lanecast RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
