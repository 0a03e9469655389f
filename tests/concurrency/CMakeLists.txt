# Concurrency suite (docs/design.md §17): shared scenes, concurrent renders and builds. Part of
# every test preset; the tsan preset builds only this suite and the kernel, with clang and LLVM's
# libomp, and loads libomp's ThreadSanitizer tool (Archer) so OpenMP's own synchronisation is
# visible to TSan instead of being reported as races.
lanecast_add_test(concurrency_test
  concurrency_support.cpp
  shared_scene_test.cpp
  concurrent_build_test.cpp
  concurrent_render_test.cpp)
