# The kernel suites (docs/design.md §5, §7, §10): equivalence with the scalar reference, the named
# intersection semantics, scene/view validation, and rendering. Helpers live in support/.
add_library(lanecast_kernel_test_support STATIC
  support/test_config.cpp
  support/random_scene.cpp
  support/sweep.cpp
  support/oracle.cpp
  support/tally.cpp)
target_include_directories(lanecast_kernel_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support
  ${CMAKE_CURRENT_SOURCE_DIR}/../bounds)
target_link_libraries(lanecast_kernel_test_support PUBLIC lanecast::kernel lanecast::scalar_ref GTest::gtest
  PRIVATE lanecast::warnings)

lanecast_add_test(kernel_equivalence_test
  equivalence_packet_test.cpp
  equivalence_coherent_test.cpp
  equivalence_stream_test.cpp
  equivalence_isa_test.cpp
  equivalence_float_double_test.cpp
  equivalence_epsilon_test.cpp)
target_link_libraries(kernel_equivalence_test PRIVATE lanecast_kernel_test_support)

lanecast_add_test(kernel_semantics_test
  semantics_cases_test.cpp
  semantics_invalid_rays_test.cpp
  semantics_geometry_test.cpp
  semantics_geometry_oracle_test.cpp
  semantics_rescale_test.cpp
  semantics_scene_test.cpp
  semantics_interval_test.cpp
  semantics_query_interval_test.cpp
  semantics_query_status_test.cpp)
target_link_libraries(kernel_semantics_test PRIVATE lanecast_kernel_test_support)

lanecast_add_test(kernel_validation_test
  validation_scene_test.cpp
  validation_isa_test.cpp
  validation_view_test.cpp)
target_link_libraries(kernel_validation_test PRIVATE lanecast_kernel_test_support)

lanecast_add_test(kernel_render_test
  render_support.cpp
  render_binning_test.cpp
  render_binning_threads_test.cpp
  render_cull_random_test.cpp
  render_cull_cases_test.cpp
  render_cull_ties_test.cpp
  render_oracle_test.cpp
  render_tracer_oracle_test.cpp
  render_figures_test.cpp
  render_tracers_test.cpp
  render_display_test.cpp
  render_frame_test.cpp
  render_parallel_plane_test.cpp
  render_grazing_plane_test.cpp
  render_threads_limit_test.cpp
  render_progress_test.cpp)
target_link_libraries(kernel_render_test PRIVATE lanecast_kernel_test_support lanecast::scenefile)

lanecast_add_test(kernel_pinhole_test
  render_support.cpp
  pinhole_support.cpp
  pinhole_validation_test.cpp
  pinhole_equivalence_test.cpp
  pinhole_reference_test.cpp
  pinhole_random_test.cpp
  pinhole_binning_threads_test.cpp)
target_link_libraries(kernel_pinhole_test PRIVATE lanecast_kernel_test_support lanecast::scenefile)

# ErrorCode on every failure site, Expected::value() on a failure, out of memory (docs/design.md §15).
lanecast_add_test(kernel_error_codes_test error_codes_test.cpp)
