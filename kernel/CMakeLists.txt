find_package(xsimd REQUIRED)
include(GNUInstallDirs)
find_package(OpenMP REQUIRED)

# The SIMD kernels are compiled once per ISA (runtime dispatch picks one per scene), for the
# ISAs in LANECAST_ISAS (isa.cmake). Those files hold only ISA-namespaced templates, so no
# inline function compiled for a wide ISA can be picked by the linker for baseline code.
include(isa.cmake)

# One folder a layer (docs/design.md, Architecture): common/ (lanes, ids, status), scene/ (the SoA store),
# isa/ (the per-ISA tables and the run-time pick), geometry/ (the solves), query/ (packet and
# stream entry kernels), bvh/ (build and traversal), render/ (tracers, display, the two cameras, the culled pass).
add_library(lanecast_kernel
  src/common/version.cpp
  src/common/status.cpp
  src/common/memory_budget.cpp
  src/common/threads.cpp
  src/common/thread_team.cpp
  src/scene/scene_builder.cpp
  src/scene/scene.cpp
  src/isa/isa.cpp
  src/bvh/bvh_build.cpp
  src/bvh/bvh_morton.cpp
  src/bvh/bvh_scene.cpp
  src/render/render.cpp
  src/render/render_kernels.cpp
  src/render/camera.cpp
  src/render/tracers.cpp
  src/render/display.cpp
  src/render/tile_lists.cpp
  src/render/ortho/ortho_bins.cpp
  src/render/ortho/ortho_order.cpp
  src/render/ortho/ortho_render.cpp
  src/render/pinhole/pinhole_packets.cpp
  src/render/pinhole/pinhole_bins.cpp
  src/render/pinhole/pinhole_render.cpp
  src/render/cull/cull_render.cpp
  ${lanecast_isa_sources})
add_library(lanecast::kernel ALIAS lanecast_kernel)
# Static (the default) or shared (-DBUILD_SHARED_LIBS=ON), position-independent either way so
# the archive can go into a host's shared library or a Python module (docs/design.md §15).
# Only the LANECAST_API symbols are exported from the shared library; everything else, detail::
# included, is hidden. SOVERSION is MAJOR.MINOR while the version is 0.x (same-minor ABI).
set_target_properties(lanecast_kernel PROPERTIES
  EXPORT_NAME kernel
  OUTPUT_NAME lanecast
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_features(lanecast_kernel PUBLIC cxx_std_20)
# Generated headers: <lanecast/export.hpp> (LANECAST_API) and <lanecast/version.hpp>.
set(lanecast_generated_include ${CMAKE_CURRENT_BINARY_DIR}/include)
include(GenerateExportHeader)
generate_export_header(lanecast_kernel BASE_NAME lanecast EXPORT_MACRO_NAME LANECAST_API
  EXPORT_FILE_NAME ${lanecast_generated_include}/lanecast/export.hpp)
configure_file(version.hpp.in ${lanecast_generated_include}/lanecast/version.hpp @ONLY)
# Internal headers are included by their layer, "bvh/bvh.hpp", from src/.
target_include_directories(lanecast_kernel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${lanecast_generated_src})
target_include_directories(lanecast_kernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${lanecast_generated_include}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# xsimd is header-only; take its include path alone (its target also names xtl, which it does
# not need here and Debian does not install with it).
target_include_directories(lanecast_kernel SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(lanecast_kernel PRIVATE $<BUILD_INTERFACE:lanecast::warnings> OpenMP::OpenMP_CXX)
target_compile_options(lanecast_kernel PRIVATE -ffp-contract=off)

include(CMakePackageConfigHelpers)
install(TARGETS lanecast_kernel EXPORT lanecastTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/lanecast ${lanecast_generated_include}/lanecast DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT lanecastTargets NAMESPACE lanecast:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lanecast)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/lanecastConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/lanecastConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lanecast)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lanecastConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lanecastConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/lanecastConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lanecast)

# lanecast.pc: paths relative to the .pc file (${pcfiledir}), so the installed tree can move.
# A static link also needs the OpenMP runtime the kernel calls: in Libs for the archive, in
# Libs.private for the shared library (which records it as its own dependency).
file(RELATIVE_PATH lanecast_pc_up ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" lanecast_pc_up "${lanecast_pc_up}")
set(LANECAST_PC_PREFIX "\${pcfiledir}/${lanecast_pc_up}")
set(LANECAST_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
set(LANECAST_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
set(lanecast_pc_openmp "")
foreach(lib IN LISTS OpenMP_CXX_LIB_NAMES)
  string(APPEND lanecast_pc_openmp " -l${lib}")
endforeach()
if(BUILD_SHARED_LIBS)
  set(LANECAST_PC_LIBS "")
  set(LANECAST_PC_LIBS_PRIVATE "${lanecast_pc_openmp}")
else()
  set(LANECAST_PC_LIBS "${lanecast_pc_openmp}")
  set(LANECAST_PC_LIBS_PRIVATE "")
endif()
configure_file(lanecast.pc.in ${CMAKE_CURRENT_BINARY_DIR}/lanecast.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lanecast.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
