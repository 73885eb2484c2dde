cmake_minimum_required(VERSION 3.25)
project(phong VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PHONG_WERROR "Treat warnings as errors" ON)
option(PHONG_TESTS "Build the tests" ON)
option(PHONG_BENCH "Build the Google Benchmark micro-benchmarks" ON)
# The Python module. The asan preset turns it OFF: Debian's uninstrumented /usr/bin/python3
# cannot load a sanitized extension (the ASan runtime must be the first library of the process),
# so neither the module nor its tests could run there.
option(PHONG_PYTHON "Build the Python module (import phong; src/python, python/phong)" ON)

find_package(glm REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(Freetype REQUIRED) # labels of `compare` panels (src/image/text)
find_package(GIF REQUIRED)      # `turntable -o out.gif` (src/image/gif)
find_package(OpenEXR REQUIRED)  # `render --aov-format exr` (src/image/exr)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLES REQUIRED IMPORTED_TARGET glesv2)
# WebP textures (src/image/webp.cpp) where libwebp-dev is installed (scripts/install-deps.sh);
# without it the build goes on and a .webp texture is refused with a line saying why.
pkg_check_modules(WEBP IMPORTED_TARGET libwebp)
if(NOT WEBP_FOUND)
  message(STATUS "phong: libwebp not found, WebP textures are refused (scripts/install-deps.sh installs libwebp-dev)")
endif()
if(PHONG_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()

# Test code itself (not the code it tests) is compiled at -O1 in optimized builds: GoogleTest's
# macros make -O3 slow to compile and gain nothing at run time. Linked by every test target.
add_library(phong_test_flags INTERFACE)
target_compile_options(phong_test_flags INTERFACE $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
# Tests find the repository's own files (examples/, node_modules/) through PHONG_SOURCE_DIR;
# the library and the program never see it (an installed phong has no source tree).
target_compile_definitions(phong_test_flags INTERFACE PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_library(phong_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false positives inside libstdc++ string concatenation at -O3 (GCC PR105651).
target_compile_options(phong_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(PHONG_WERROR)
  target_compile_options(phong_warnings INTERFACE -Werror)
endif()

# The public API: include/phong/.
add_library(phong_api INTERFACE)
target_include_directories(phong_api INTERFACE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(phong_api INTERFACE glm::glm phong_warnings)
target_compile_definitions(phong_api INTERFACE PHONG_VERSION="${PROJECT_VERSION}")

# phong_folder(NAME DEPS...): a static library of src/NAME/*.cpp, and, with tests on, a test
# executable of src/NAME/*_test.cpp that sits beside the code it tests.
function(phong_folder name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  list(REMOVE_ITEM sources ${tests} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  if(sources OR PHONG_EXTRA_SOURCES)
    add_library(phong_${name} STATIC ${sources} ${PHONG_EXTRA_SOURCES})
    target_link_libraries(phong_${name} PUBLIC phong_api ${ARGN})
  else()
    add_library(phong_${name} INTERFACE)
    target_link_libraries(phong_${name} INTERFACE phong_api ${ARGN})
  endif()
  if(PHONG_TESTS AND tests)
    add_executable(phong_${name}_test ${tests})
    target_link_libraries(phong_${name}_test PRIVATE phong_${name} phong_testing phong_test_flags GTest::gtest_main)
    gtest_discover_tests(phong_${name}_test WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
                         PROPERTIES LABELS ${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(src/image)
add_subdirectory(src/scene)
add_subdirectory(src/shading)
add_subdirectory(src/gl)
add_subdirectory(src/soft)
add_subdirectory(bench/baseline) # the minimal GLES program `phong bench` compares with
add_subdirectory(src/library)
add_subdirectory(src/batch)
add_subdirectory(src/cli)
add_subdirectory(src/viewer)
# libphong.so, phong::phong, phong.pc, the man page and `cmake --install` (cmake/package.cmake).
include(cmake/package.cmake)
if(PHONG_PYTHON)
  add_subdirectory(src/python)
  add_subdirectory(src/python/batch) # phong._batch: phong.batch and phong.dask
endif()
if(PHONG_TESTS)
  add_subdirectory(tests)
endif()
if(PHONG_BENCH)
  add_subdirectory(bench)
endif()
option(PHONG_FUZZ "Build the libFuzzer targets of fuzz/ (clang; the asan preset)" OFF)
if(PHONG_FUZZ)
  add_subdirectory(fuzz)
endif()

# Sanitizer builds only (the asan preset): in every executable a no-op dlclose(), so that
# Mesa's DRI driver stays mapped until LeakSanitizer's check at exit, and AddressSanitizer's
# default options (the reasons are in cmake/sanitizer_hooks.cpp). Never in a release build.
option(PHONG_SANITIZER_HOOKS "Link cmake/sanitizer_hooks.cpp into every executable (sanitizer builds only)" OFF)
if(PHONG_SANITIZER_HOOKS)
  add_library(phong_sanitizer_hooks OBJECT ${CMAKE_SOURCE_DIR}/cmake/sanitizer_hooks.cpp)
  target_link_libraries(phong_sanitizer_hooks PRIVATE phong_warnings)
  # phong_executables(DIR OUT): every executable target defined in DIR or below it.
  function(phong_executables dir out)
    set(found)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      if(type STREQUAL "EXECUTABLE")
        list(APPEND found ${target})
      endif()
    endforeach()
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    foreach(subdir IN LISTS subdirs)
      phong_executables(${subdir} below)
      list(APPEND found ${below})
    endforeach()
    set(${out} ${found} PARENT_SCOPE)
  endfunction()
  phong_executables(${CMAKE_SOURCE_DIR} executables)
  foreach(target IN LISTS executables)
    target_link_libraries(${target} PRIVATE phong_sanitizer_hooks)
    target_link_options(${target} PRIVATE -Wl,--export-dynamic-symbol=dlclose)
  endforeach()
endif()
