# Decides the default of LANECAST_BUILD_PYTHON: ON when Debian's interpreter (or the one given
# as -DPython_EXECUTABLE=...) has numpy and pybind11 is installed. Debian's /usr/bin/python3
# is preferred over a `python3` found earlier on PATH (e.g. a pyenv shim), which does not see
# Debian's python3-numpy, python3-pytest and python3-dask (docs/design.md §16).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG QUIET)
if(Python_NumPy_FOUND AND Python_Development.Module_FOUND AND pybind11_FOUND AND PROJECT_IS_TOP_LEVEL)
  set(lanecast_python_default ON)
else()
  set(lanecast_python_default OFF)
endif()
