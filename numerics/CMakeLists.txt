# lanecast_numerics (lanecast::numerics): the stiff-case families of docs/design.md §8, the
# __float128 reference adapter and the error metrics. Shared by the error report
# (bench/report) and the stiff-case tests (tests/stiff); the top-level CMakeLists adds it
# when either is built.
add_library(lanecast_numerics STATIC
  src/sampling.cpp
  src/families.cpp
  src/family_regular.cpp
  src/family_far_small.cpp
  src/family_huge_near.cpp
  src/family_tangent.cpp
  src/family_surface.cpp
  src/family_grazing.cpp
  src/family_overflow.cpp
  src/paths.cpp
  src/root_geometry.cpp
  src/quad_reference.cpp
  src/verdict.cpp
  src/error_stats.cpp
  src/evaluate.cpp)
add_library(lanecast::numerics ALIAS lanecast_numerics)
target_include_directories(lanecast_numerics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(lanecast_numerics PUBLIC cxx_std_20)
# scalar_ref is PUBLIC: the reference header exposes scalar_ref::Vector3D<__float128>.
target_link_libraries(lanecast_numerics PUBLIC lanecast::kernel lanecast::scalar_ref PRIVATE lanecast::warnings)
