# The pytest suites of the Python module and of the Dask example (docs/design.md §16), run by
# Debian's interpreter (the one the module was built for) with the module's build directory on
# PYTHONPATH. An empty collection (pytest's exit status 5) fails like any other non-zero status.
set(lanecast_pytest_env
  "PYTHONPATH=$<TARGET_FILE_DIR:lanecast_python>"
  "LANECAST_EXE=$<TARGET_FILE:lanecast>"
  "LANECAST_SCENES_DIR=${PROJECT_SOURCE_DIR}/examples/scenes"
  "PYTHONDONTWRITEBYTECODE=1")
set(lanecast_pytest ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider --rootdir=${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME python.module
  COMMAND ${lanecast_pytest} ${CMAKE_CURRENT_SOURCE_DIR} --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_dask_example.py
          --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_plots.py --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_pip_install.py)
add_test(NAME python.dask_example COMMAND ${lanecast_pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test_dask_example.py)
# bench/plots.py on the committed bench/results. Without matplotlib its tests skip; -rs prints
# the reason, which CTest then reports as a skip rather than a pass.
add_test(NAME python.plots COMMAND ${lanecast_pytest} -rs ${CMAKE_CURRENT_SOURCE_DIR}/test_plots.py)
# `pip install` of this clone into a fresh venv (test_pip_install.py): it compiles the module in
# a new CMake directory, ~15 s when ccache (CCACHE_BASEDIR at the clone, as .ci/test sets it)
# has the objects, ~150 s on two cores without it.
add_test(NAME python.pip_install COMMAND ${lanecast_pytest} ${CMAKE_CURRENT_SOURCE_DIR}/test_pip_install.py)
set_tests_properties(python.module python.dask_example python.plots python.pip_install
                     PROPERTIES ENVIRONMENT "${lanecast_pytest_env}")
set_tests_properties(python.plots PROPERTIES SKIP_REGULAR_EXPRESSION "could not import 'matplotlib'")
set_tests_properties(python.dask_example PROPERTIES TIMEOUT 600)
set_tests_properties(python.pip_install PROPERTIES TIMEOUT 1800)
