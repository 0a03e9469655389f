cmake_minimum_required(VERSION 3.25)
project(lanecast VERSION 0.2.0 LANGUAGES CXX)

option(LANECAST_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(LANECAST_BUILD_BENCH "Build the benchmarks and the error report" ${PROJECT_IS_TOP_LEVEL})
option(LANECAST_BUILD_EXAMPLES "Build the lanecast tool" ${PROJECT_IS_TOP_LEVEL})
option(LANECAST_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
include(python/python_deps.cmake)
option(LANECAST_BUILD_PYTHON "Build the Python module (pybind11, numpy)" ${lanecast_python_default})
option(LANECAST_CCACHE "Compile through ccache when it is installed (top-level builds only)" ON)
# The tool's and the test programs' sources compiled a few to a translation unit: each of their
# files includes CLI11 or GoogleTest and the scalar reference, whose inline code every unit would
# otherwise compile again (most of a cold build, and more under the sanitizers).
option(LANECAST_UNITY_BUILD "Unity builds of the tool and the test programs" ${PROJECT_IS_TOP_LEVEL})

if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS ON)  # __float128 in scalar_ref
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  # The same sources are compiled for every preset and every fresh clone (CI); ccache answers
  # the repeats. It caches compiler outputs only, so a missing package still fails the build.
  if(LANECAST_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    find_program(LANECAST_CCACHE_PROGRAM ccache)
    if(LANECAST_CCACHE_PROGRAM)
      set(CMAKE_CXX_COMPILER_LAUNCHER "${LANECAST_CCACHE_PROGRAM}")
    endif()
  endif()
endif()

# One interface target carries the project's warnings and floating-point contract.
# -ffp-contract=off: no fused multiply-add unless written, so kernel, reference and every
# ISA round the same way and equivalence bounds mean the same on every compiler.
# -ffast-math is never used.
add_library(lanecast_warnings INTERFACE)
add_library(lanecast::warnings ALIAS lanecast_warnings)
target_compile_options(lanecast_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -ffp-contract=off)

if(LANECAST_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(kernel)
add_subdirectory(scalar_ref)
if(LANECAST_BUILD_TESTS OR LANECAST_BUILD_BENCH)
  add_subdirectory(numerics)  # lanecast::numerics: shared by tests/stiff and bench/report
endif()
if(LANECAST_BUILD_EXAMPLES OR LANECAST_BUILD_TESTS OR LANECAST_BUILD_FUZZERS OR LANECAST_BUILD_PYTHON)
  add_subdirectory(scenefile)  # lanecast::scenefile: scene files, rays, hits, PNG
endif()
if(LANECAST_BUILD_EXAMPLES OR LANECAST_BUILD_TESTS)
  add_subdirectory(examples)   # the lanecast tool
endif()
if(LANECAST_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(LANECAST_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(LANECAST_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(LANECAST_BUILD_BENCH)
  add_subdirectory(bench)
endif()
