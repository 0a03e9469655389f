# A minimal host application of an installed lanecast. Not part of the main build:
#   cmake -S . -B build -G Ninja && cmake --build build --target install      (in the lanecast root)
#   cmake -S examples/host -B build-host -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build build-host
cmake_minimum_required(VERSION 3.25)
project(lanecast_host LANGUAGES CXX)

find_package(lanecast REQUIRED)

add_executable(host main.cpp)
target_link_libraries(host PRIVATE lanecast::kernel)
