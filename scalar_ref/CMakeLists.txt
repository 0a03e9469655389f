# The scalar reference (docs/design.md §7): the chapter's classes, header-only, templated on Real
# (float, double, long double, __float128). Independent of kernel/ by design. Not installed.
add_library(lanecast_scalar_ref INTERFACE)
add_library(lanecast::scalar_ref ALIAS lanecast_scalar_ref)
target_include_directories(lanecast_scalar_ref INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(lanecast_scalar_ref INTERFACE cxx_std_20)
# Consumers compile the reference's templates: pin contraction there too (docs/design.md §6).
target_compile_options(lanecast_scalar_ref INTERFACE -ffp-contract=off)
target_link_libraries(lanecast_scalar_ref INTERFACE quadmath)

if(LANECAST_BUILD_TESTS)
  # The top level enables testing before adding this directory, so CTest sees the test.
  add_executable(scalar_ref_selftest selftest.cpp selftest_render.cpp selftest_camera.cpp)
  target_link_libraries(scalar_ref_selftest PRIVATE lanecast::scalar_ref lanecast::warnings)
  add_test(NAME scalar_ref_selftest COMMAND scalar_ref_selftest)
endif()
