# BVH against brute force, bit for bit, on every query path (docs/design.md §12).
lanecast_add_test(bvh_test bvh_scenes.cpp bvh_equivalence_test.cpp)
target_link_libraries(bvh_test PRIVATE lanecast_kernel_test_support)
