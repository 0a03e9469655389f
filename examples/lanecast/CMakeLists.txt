find_package(CLI11 REQUIRED)

add_executable(lanecast
  main.cpp
  choices.cpp
  common_options.cpp
  render_command.cpp
  cast_command.cpp
  scenes_command.cpp)
target_link_libraries(lanecast PRIVATE lanecast::scenefile lanecast::kernel CLI11::CLI11 lanecast::warnings)

if(LANECAST_BUILD_EXAMPLES)
  include(GNUInstallDirs)
  install(TARGETS lanecast RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
