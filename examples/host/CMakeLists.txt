# Minimal host applications of an installed lanecast. Not part of the main build:
#   cmake --preset release && cmake --build build/release && cmake --install build/release --prefix <prefix>
#   cmake -S examples/host -B build-host -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-host
# `host` links lanecast::kernel alone (static or shared, whichever was installed); `host_scene`
# also uses lanecast::scenefile when the package has it (a kernel-only install does not).
cmake_minimum_required(VERSION 3.25)
project(lanecast_host LANGUAGES CXX)

find_package(lanecast 0.2 REQUIRED OPTIONAL_COMPONENTS scenefile)

add_executable(host main.cpp)
target_link_libraries(host PRIVATE lanecast::kernel)

if(TARGET lanecast::scenefile)
  add_executable(host_scene scene_main.cpp)
  target_link_libraries(host_scene PRIVATE lanecast::scenefile lanecast::kernel)
endif()
