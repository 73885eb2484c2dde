# The installed package: each public header compiles alone, and `cmake --install` into a
# temporary prefix gives a package that examples/cpp builds against (find_package and
# pkg-config), whose program draws what the installed `phong render` draws.
add_test(NAME install.public_headers_compile_alone
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/public_headers_test.sh ${CMAKE_CXX_COMPILER}
                 ${CMAKE_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/include)
set_tests_properties(install.public_headers_compile_alone PROPERTIES LABELS install TIMEOUT 300)
# Not in sanitizer builds: the installed library would need the sanitizer runtime in every
# program linked against it, which the example (a user's program) does not have.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  return()
endif()
add_test(NAME install.package_builds_and_runs_the_example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/examples/cpp
                 ${CMAKE_CXX_COMPILER} $<IF:$<BOOL:${PHONG_PYTHON}>,${Python3_EXECUTABLE},none>)
set_tests_properties(install.package_builds_and_runs_the_example PROPERTIES LABELS install TIMEOUT 300)
