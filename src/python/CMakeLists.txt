# `import phong`: the pybind11 extension phong._phong (this folder) and the pure-Python package
# python/phong/ around it, laid out together in build/python/phong so that
# PYTHONPATH=build/release/python works from the build tree; `cmake --install` puts the same
# package into PREFIX's Python path (PHONG_PYTHON_INSTALL_DIR).
# Debian's interpreter, never a pyenv one on PATH: it has python3-numpy, -pybind11, -pytest.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(PHONG_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no LTO (it doubles this folder's build time on a 2-core machine, and the frame
# time is spent in libphong, not here) and no strip (symbols for a debugger).
pybind11_add_module(phong_python MODULE NO_EXTRAS ${binding_sources})
# Only the public API (include/phong/) and the shared library: the module is a C++ user like any.
target_link_libraries(phong_python PRIVATE phong::phong phong_warnings)
set_target_properties(phong_python PROPERTIES OUTPUT_NAME _phong LIBRARY_OUTPUT_DIRECTORY ${PHONG_PYTHON_DIR}/phong)

# The pure-Python files beside the extension, copied at build time (new files are picked up).
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/phong/*.py ${CMAKE_SOURCE_DIR}/python/phong/*.pyi
     ${CMAKE_SOURCE_DIR}/python/phong/py.typed)
set(copied)
foreach(file IN LISTS package_files)
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${PHONG_PYTHON_DIR}/phong/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${PHONG_PYTHON_DIR}/phong/${name}
                     DEPENDS ${file} VERBATIM)
  list(APPEND copied ${PHONG_PYTHON_DIR}/phong/${name})
endforeach()
add_custom_target(phong_python_package ALL DEPENDS ${copied})
add_dependencies(phong_python phong_python_package)

# PREFIX/lib/python3.X/dist-packages on Debian (where its python3 looks under /usr/local),
# site-packages elsewhere; the extension finds libphong.so relative to itself.
if(EXISTS /usr/lib/python3/dist-packages)
  set(site dist-packages)
else()
  set(site site-packages)
endif()
set(PHONG_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${site}
    CACHE STRING "Where `cmake --install` puts the phong package, relative to the prefix")
file(RELATIVE_PATH to_lib /${PHONG_PYTHON_INSTALL_DIR}/phong /${CMAKE_INSTALL_LIBDIR})
set_target_properties(phong_python PROPERTIES INSTALL_RPATH "$ORIGIN/${to_lib}")
install(TARGETS phong_python LIBRARY DESTINATION ${PHONG_PYTHON_INSTALL_DIR}/phong)
install(FILES ${package_files} DESTINATION ${PHONG_PYTHON_INSTALL_DIR}/phong)
