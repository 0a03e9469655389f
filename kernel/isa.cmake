# The ISAs compiled into the kernel (docs/design.md §1). Each ISA is three SIMD files holding the
# same templates: the query kernels of each precision (apart, so that the two largest files of
# the build compile in parallel) and the pinhole tiles. The run-time pick (src/isa/isa.cpp)
# chooses among the compiled ISAs the CPU runs. "host" compiles only the widest ISA the
# configuring machine runs (from /proc/cpuinfo): the sanitizer and fuzzer presets use it, since
# their build time is mostly these files, and the Release build covers every ISA.
set(LANECAST_ISAS "sse4.2;avx2;avx512" CACHE STRING
    "ISAs compiled into the kernel: a list of sse4.2, avx2, avx512; or host (the widest this machine runs)")

set(lanecast_isas ${LANECAST_ISAS})
if(lanecast_isas STREQUAL "host")
  if(NOT EXISTS /proc/cpuinfo)
    message(FATAL_ERROR "LANECAST_ISAS=host reads /proc/cpuinfo, which this machine lacks: list the ISAs instead")
  endif()
  file(STRINGS /proc/cpuinfo lanecast_cpu_flags REGEX "^flags" LIMIT_COUNT 1)
  set(lanecast_isas sse4.2)
  if(lanecast_cpu_flags MATCHES " avx2( |$)")
    set(lanecast_isas avx2)
  endif()
  if(lanecast_isas STREQUAL "avx2" AND lanecast_cpu_flags MATCHES " avx512f( |$)" AND lanecast_cpu_flags MATCHES " avx512bw( |$)"
     AND lanecast_cpu_flags MATCHES " avx512dq( |$)" AND lanecast_cpu_flags MATCHES " avx512vl( |$)")
    set(lanecast_isas avx512)
  endif()
  message(STATUS "lanecast: LANECAST_ISAS=host compiles ${lanecast_isas}")
endif()

# Per ISA: its file stem and the flags it is compiled with (isa.cpp's cpu_has checks the same).
# -Wno-(maybe-)uninitialized: GCC 12 false positives inside its own avx512fintrin.h.
set(lanecast_isa_stem_sse4.2 sse42)
set(lanecast_isa_flags_sse4.2 "-msse4.2;-mpopcnt")
set(lanecast_isa_stem_avx2 avx2)
set(lanecast_isa_flags_avx2 "-mavx2;-mpopcnt")
set(lanecast_isa_flags_avx2 "${lanecast_isa_flags_avx2}" PARENT_SCOPE)  # also bench/perf's visit counters, tests/bvh
set(lanecast_isa_stem_avx512 avx512)
set(lanecast_isa_flags_avx512 "-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl;-mavx2;-mpopcnt;$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>;$<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized>")
set(lanecast_isa_flags_avx512 "${lanecast_isa_flags_avx512}" PARENT_SCOPE)  # also tests/bvh's grouped node test

set(lanecast_isa_sources "")
foreach(isa IN ITEMS sse4.2 avx2 avx512)
  set(stem ${lanecast_isa_stem_${isa}})
  if(isa IN_LIST lanecast_isas)
    set(lanecast_compiled_${stem} true)
    set(files src/isa/isa_${stem}_f32.cpp src/isa/isa_${stem}_f64.cpp src/isa/render_isa_${stem}.cpp)
    set_source_files_properties(${files} PROPERTIES COMPILE_OPTIONS "${lanecast_isa_flags_${isa}}")
    list(APPEND lanecast_isa_sources ${files})
  else()
    set(lanecast_compiled_${stem} false)
  endif()
endforeach()
foreach(isa IN LISTS lanecast_isas)
  if(NOT isa MATCHES "^(sse4\\.2|avx2|avx512)$")
    message(FATAL_ERROR "LANECAST_ISAS: unknown ISA \"${isa}\" (sse4.2, avx2, avx512 or host)")
  endif()
endforeach()
if(NOT lanecast_isa_sources)
  message(FATAL_ERROR "LANECAST_ISAS is empty: list at least one of sse4.2, avx2, avx512")
endif()

# src/isa/compiled_isas.hpp (private, generated): which tables isa.cpp may name.
set(lanecast_generated_src ${CMAKE_CURRENT_BINARY_DIR}/src)
string(REPLACE ";" " " LANECAST_ISAS_COMPILED "${lanecast_isas}")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/isa/compiled_isas.hpp.in ${lanecast_generated_src}/isa/compiled_isas.hpp @ONLY)
