# BVH against brute force, bit for bit, on every query path (docs/design.md §12).
lanecast_add_test(bvh_test bvh_scenes.cpp bvh_equivalence_test.cpp bvh_packet_test.cpp bvh_scene_storage_test.cpp
                  bvh_stream_test.cpp)
target_link_libraries(bvh_test PRIVATE lanecast_kernel_test_support)

# 2^24 + 10 spheres in float: ids beyond float's integers. Heavy: not run under the sanitizers.
add_executable(bvh_large_ids_test bvh_large_ids_test.cpp)
target_link_libraries(bvh_large_ids_test PRIVATE lanecast::kernel GTest::gtest_main lanecast::warnings)
gtest_discover_tests(bvh_large_ids_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS heavy TIMEOUT 600)

# The builder's Morton order, an internal step (kernel/src/bvh/bvh_morton.hpp) tested directly.
lanecast_add_test(bvh_morton_test bvh_morton_test.cpp)
target_include_directories(bvh_morton_test PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)

# The outward rounding helper (kernel/src/common/rounding.hpp), an internal header tested directly.
lanecast_add_test(rounding_test rounding_test.cpp)
target_include_directories(rounding_test PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)

# The packet traversal's bit-matrix steps and the float rays' box pad (kernel/src/common/bit_matrix.hpp,
# kernel/src/bvh/float_pad.hpp), internal helpers tested directly.
lanecast_add_test(packet_bits_test packet_bits_test.cpp)
target_include_directories(packet_bits_test PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)

# The walks' visit counting (kernel/src/bvh/bvh_counts.hpp), instantiated for AVX2 as the
# benchmarks' visit counters are (bench/perf/visit_counts.cpp).
find_package(xsimd REQUIRED)
lanecast_add_test(visit_counts_test visit_counts_test.cpp)
target_include_directories(visit_counts_test PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)
target_include_directories(visit_counts_test SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(visit_counts_test PRIVATE ${lanecast_isa_flags_avx2})

# The grouped node test against the per-ray one (grouped_node_check.hpp), once per ISA that has
# it, each file with that ISA's flags; a CPU without the ISA skips its test.
foreach(isa avx2 avx512)
  lanecast_add_test(grouped_node_${isa}_test grouped_node_${isa}_test.cpp)
  target_include_directories(grouped_node_${isa}_test PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)
  target_include_directories(grouped_node_${isa}_test SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_options(grouped_node_${isa}_test PRIVATE ${lanecast_isa_flags_${isa}})
endforeach()
