# The Python module `lanecast` (docs/design.md §16), for Debian's /usr/bin/python3 (see
# python_deps.cmake). It links the kernel and the scene-file library statically, so both are
# compiled as position-independent code. NO_EXTRAS: no link-time optimization (the work is in
# the kernel, which is not LTO-compiled anyway).
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG REQUIRED)

set_target_properties(lanecast_kernel lanecast_scenefile PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(lanecast_python MODULE NO_EXTRAS
  src/module.cpp
  src/names.cpp
  src/arrays.cpp
  src/ray_inputs.cpp
  src/py_scene.cpp
  src/queries.cpp
  src/render_binding.cpp
  src/render_outputs.cpp
  src/camera_rays.cpp
  src/camera_arg.cpp
  src/cast_rays.cpp
  src/scene_pickle.cpp
  src/signals.cpp
  src/paths.cpp
  src/query_args.cpp)
set_target_properties(lanecast_python PROPERTIES OUTPUT_NAME lanecast)
target_link_libraries(lanecast_python PRIVATE lanecast::kernel lanecast::scenefile lanecast::warnings)
target_compile_definitions(lanecast_python PRIVATE LANECAST_VERSION="${PROJECT_VERSION}")

# Where `cmake --install` puts the module, relative to the install prefix: Debian's interpreter
# searches <prefix>/lib/python3.X/dist-packages for prefix /usr and /usr/local; other
# interpreters use sysconfig's posix_prefix layout (lib/python3.X/site-packages). With any other
# prefix, add that directory to PYTHONPATH.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
    "import sysconfig as s; v='%d.%d' % tuple(map(int, s.get_python_version().split('.'))); print('lib/python%s/dist-packages' % v if 'deb_system' in s.get_scheme_names() else s.get_path('platlib', 'posix_prefix', vars={'platbase': '.', 'base': '.'})[2:])"
  OUTPUT_VARIABLE lanecast_python_layout OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(LANECAST_PYTHON_INSTALL_DIR "${lanecast_python_layout}" CACHE STRING
  "Install directory of the Python module, relative to CMAKE_INSTALL_PREFIX")
# Installed as `pip install .` installs it (setup.py, docs/design.md §16): the package directory
# lanecast/ with the module as __init__<suffix>, its stubs and the PEP 561 marker.
get_target_property(lanecast_python_suffix lanecast_python SUFFIX)
install(FILES $<TARGET_FILE:lanecast_python> DESTINATION ${LANECAST_PYTHON_INSTALL_DIR}/lanecast
        RENAME __init__${lanecast_python_suffix})
install(FILES lanecast/__init__.pyi lanecast/py.typed DESTINATION ${LANECAST_PYTHON_INSTALL_DIR}/lanecast)

# The C++ side of python/bench/compare.py (Python against the C++ stream API, README "Python").
add_executable(lanecast_stream_timing bench/stream_timing.cpp)
target_link_libraries(lanecast_stream_timing PRIVATE lanecast::kernel lanecast::scenefile lanecast::warnings)
