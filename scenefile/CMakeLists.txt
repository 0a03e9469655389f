# lanecast::scenefile: the scene files, rays and hits files and PNGs that the tool, the Python
# module, the benchmarks and the tests read and write (docs/design.md §11), installed beside the
# kernel.
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)

# The built-in scenes are the JSON files of examples/scenes/, embedded as raw string literals.
# Generated at build time so that editing a scene file rebuilds the table.
set(lanecast_scene_files
  ${PROJECT_SOURCE_DIR}/examples/scenes/chapter3-opener.json
  ${PROJECT_SOURCE_DIR}/examples/scenes/fig3-18-red-sphere.json
  ${PROJECT_SOURCE_DIR}/examples/scenes/fig3-20-two-spheres-plane.json
  ${PROJECT_SOURCE_DIR}/examples/scenes/fig3-21-two-spheres-plane-300.json)
set(lanecast_scene_data ${CMAKE_CURRENT_BINARY_DIR}/builtin_scene_data.cpp)
add_custom_command(
  OUTPUT ${lanecast_scene_data}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${lanecast_scene_data} "-DINPUTS=${lanecast_scene_files}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenes.cmake
  DEPENDS ${lanecast_scene_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_scenes.cmake
  COMMENT "Embedding the built-in scene files"
  VERBATIM)

add_library(lanecast_scenefile STATIC
  src/atomic_file.cpp
  src/temp_cleanup.cpp
  src/text_file.cpp
  src/json_fields.cpp
  src/scene_sax.cpp
  src/scene_file.cpp
  src/sphere_array.cpp
  src/npy_rows.cpp
  src/builtin_scenes.cpp
  src/random_scene.cpp
  src/rays_csv.cpp
  src/ray_lines.cpp
  src/line_reader.cpp
  src/npy_header.cpp
  src/npy_writer.cpp
  src/output.cpp
  src/same_file.cpp
  src/hits_csv.cpp
  src/png_writer.cpp
  ${lanecast_scene_data})
add_library(lanecast::scenefile ALIAS lanecast_scenefile)
target_include_directories(lanecast_scenefile
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(lanecast_scenefile PROPERTIES EXPORT_NAME scenefile POSITION_INDEPENDENT_CODE ON)
target_compile_features(lanecast_scenefile PUBLIC cxx_std_20)
target_link_libraries(lanecast_scenefile PUBLIC lanecast::kernel
  PRIVATE nlohmann_json::nlohmann_json PNG::PNG $<BUILD_INTERFACE:lanecast::warnings>)

# Installed as lanecast::scenefile in the lanecast package (lanecastConfig.cmake loads it and
# finds nlohmann_json and PNG), so hosts read the same scene files, rays CSV and PNGs.
include(GNUInstallDirs)
install(TARGETS lanecast_scenefile EXPORT lanecastScenefileTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The headers are <lanecast/scenefile/...>; <scenefile/...> forwards to them (deprecated, kept for
# one minor version: docs/design.md §15).
install(DIRECTORY include/lanecast include/scenefile DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT lanecastScenefileTargets NAMESPACE lanecast:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lanecast)

# lanecast-scenefile.pc beside lanecast.pc, its paths relative to the .pc file as there.
file(RELATIVE_PATH lanecast_scenefile_pc_up ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" lanecast_scenefile_pc_up "${lanecast_scenefile_pc_up}")
set(LANECAST_PC_PREFIX "\${pcfiledir}/${lanecast_scenefile_pc_up}")
configure_file(lanecast-scenefile.pc.in ${CMAKE_CURRENT_BINARY_DIR}/lanecast-scenefile.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lanecast-scenefile.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
