# phong._batch: the batch library (include/phong/batch.hpp) for python/phong/batch.py and
# python/phong/dask.py, beside phong._phong in build/python/phong (src/python/CMakeLists.txt
# lays out the package and copies the .py files, these two included).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(phong_python_batch MODULE ${CMAKE_CURRENT_SOURCE_DIR}/batch_module.cpp)
# Only the public API and the shared library, like phong._phong.
target_link_libraries(phong_python_batch PRIVATE phong::phong phong_warnings)
set_target_properties(phong_python_batch PROPERTIES OUTPUT_NAME _batch LIBRARY_OUTPUT_DIRECTORY
                                                    ${CMAKE_BINARY_DIR}/python/phong)
add_dependencies(phong_python_batch phong_python_package)
file(RELATIVE_PATH to_lib /${PHONG_PYTHON_INSTALL_DIR}/phong /${CMAKE_INSTALL_LIBDIR})
set_target_properties(phong_python_batch PROPERTIES INSTALL_RPATH "$ORIGIN/${to_lib}")
install(TARGETS phong_python_batch LIBRARY DESTINATION ${PHONG_PYTHON_INSTALL_DIR}/phong)
