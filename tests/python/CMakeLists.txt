# The Python tests (pytest, Debian's python3-pytest): one ctest test per file, run against the
# build tree's package (build/python) and `phong` program. Not in the asan preset, which builds
# no module (PHONG_PYTHON is OFF there: see CMakePresets.json).
set(python_tests_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "PHONG_BINARY=$<TARGET_FILE:phong>"
                     "PHONG_SOURCE_DIR=${CMAKE_SOURCE_DIR}" "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test IN LISTS python_tests)
  get_filename_component(name ${test} NAME_WE)
  # -p no:cacheprovider: pytest writes nothing into the source tree.
  add_test(NAME python.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${python_tests_env}" LABELS python TIMEOUT 300)
endforeach()
