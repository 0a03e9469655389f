find_package(PNG REQUIRED)

# Unit tests of the scene-file library (parsing, built-ins, CSV, atomic output, PNG).
lanecast_add_test(scenefile_test
  scene_file_test.cpp
  scene_limits_test.cpp
  scene_load_time_test.cpp
  sphere_array_test.cpp
  builtin_scenes_test.cpp
  rays_csv_test.cpp
  atomic_file_test.cpp
  output_faults_test.cpp
  same_file_test.cpp
  png_writer_test.cpp
  npy_header_test.cpp
  npy_bytes.cpp
  temp_dir.cpp
  png_read.cpp)
target_link_libraries(scenefile_test PRIVATE lanecast::scenefile PNG::PNG)
target_compile_definitions(scenefile_test PRIVATE LANECAST_SCENES_DIR="${PROJECT_SOURCE_DIR}/examples/scenes")

# End-to-end tests that run the built `lanecast` binary in a temporary directory.
if(TARGET lanecast)
  lanecast_add_test(cli_test
    cli_render_test.cpp
    cli_cast_test.cpp
    cli_errors_test.cpp
    cli_scene_limits_test.cpp
    cli_sphere_array_test.cpp
    cli_pipe_test.cpp
    cli_npy_test.cpp
    cli_formats_test.cpp
    cli_progress_test.cpp
    cli_memory_test.cpp
    cli_camera_test.cpp
    cli_query_test.cpp
    npy_bytes.cpp
    cli_faults_test.cpp
    cli_fatal_paths_test.cpp
    cli_threads_test.cpp
    cli_same_output_test.cpp
    cli_version_test.cpp
    cli_run.cpp
    temp_dir.cpp
    png_read.cpp)
  target_link_libraries(cli_test PRIVATE PNG::PNG lanecast::scenefile)
  target_compile_definitions(cli_test PRIVATE LANECAST_EXE="$<TARGET_FILE:lanecast>")
  add_dependencies(cli_test lanecast)
  if(LANECAST_BUILD_BENCH)  # the error report's outputs under a file-size limit
    target_compile_definitions(cli_test PRIVATE LANECAST_REPORT_EXE="$<TARGET_FILE:lanecast_error_report>")
    add_dependencies(cli_test lanecast_error_report)
  endif()
endif()
