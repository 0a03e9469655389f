find_package(xsimd REQUIRED)
find_package(OpenMP REQUIRED)

# The SIMD kernels are compiled once per ISA (runtime dispatch picks one per scene).
# Those files hold only ISA-namespaced templates, so no inline function compiled for a
# wide ISA can be picked by the linker for baseline code.
set(lanecast_isa_sources
  src/isa_sse42.cpp
  src/isa_avx2.cpp
  src/isa_avx512.cpp
  src/pinhole_isa_sse42.cpp
  src/pinhole_isa_avx2.cpp
  src/pinhole_isa_avx512.cpp)
set_source_files_properties(src/isa_sse42.cpp src/pinhole_isa_sse42.cpp PROPERTIES COMPILE_OPTIONS "-msse4.2;-mpopcnt")
set_source_files_properties(src/isa_avx2.cpp src/pinhole_isa_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mpopcnt")
# -Wno-(maybe-)uninitialized: GCC 12 false positives inside its own avx512fintrin.h.
set_source_files_properties(src/isa_avx512.cpp src/pinhole_isa_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl;-mavx2;-mpopcnt;$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>;$<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized>")

add_library(lanecast_kernel
  src/status.cpp
  src/isa.cpp
  src/scene_builder.cpp
  src/scene.cpp
  src/bvh_build.cpp
  src/bvh_scene.cpp
  src/bins.cpp
  src/ortho_render.cpp
  src/camera.cpp
  src/pinhole_packets.cpp
  src/pinhole_bins.cpp
  src/pinhole_render.cpp
  src/tracers.cpp
  src/render.cpp
  src/memory_budget.cpp
  src/display.cpp
  ${lanecast_isa_sources})
add_library(lanecast::kernel ALIAS lanecast_kernel)
set_target_properties(lanecast_kernel PROPERTIES EXPORT_NAME kernel OUTPUT_NAME lanecast)
target_compile_features(lanecast_kernel PUBLIC cxx_std_20)
target_include_directories(lanecast_kernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# xsimd is header-only; take its include path alone (its target also names xtl, which it does
# not need here and Debian does not install with it).
target_include_directories(lanecast_kernel SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(lanecast_kernel PRIVATE $<BUILD_INTERFACE:lanecast::warnings> OpenMP::OpenMP_CXX)
target_compile_options(lanecast_kernel PRIVATE -ffp-contract=off)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS lanecast_kernel EXPORT lanecastTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/lanecast DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT lanecastTargets NAMESPACE lanecast:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lanecast)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/lanecastConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/lanecastConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lanecast)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lanecastConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lanecastConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/lanecastConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lanecast)
