# The interactive viewer (`phong view`): GLFW + OpenGL ES 3 + Dear ImGui on the desktop, and
# the same viewer for the browser (web/, built with Debian's emscripten when it is present).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
phong_folder(viewer phong_gl phong_soft phong_scene phong_image PkgConfig::GLFW PkgConfig::IMGUI)
# `phong view` lives in src/cli with the other subcommands and calls into this folder.
target_link_libraries(phong_cli PUBLIC phong_viewer)

# The browser build (web/build.sh), part of the normal build where Debian's emscripten is
# installed, so that `make test` can open it in chromium; `make web` runs the same script.
option(PHONG_WEB "Build the browser viewer when em++ is installed" ON)
find_program(PHONG_EMXX em++)
set(PHONG_WEB_DIR ${CMAKE_BINARY_DIR}/web)
if(PHONG_EMXX AND PHONG_WEB)
  file(GLOB web_inputs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/web/* ${CMAKE_SOURCE_DIR}/web/compat/*
       ${CMAKE_SOURCE_DIR}/src/scene/*.?pp ${CMAKE_SOURCE_DIR}/src/gl/*.?pp ${CMAKE_SOURCE_DIR}/src/viewer/*.?pp
       ${CMAKE_SOURCE_DIR}/include/phong/*.hpp ${CMAKE_SOURCE_DIR}/shaders/*)
  add_custom_command(OUTPUT ${PHONG_WEB_DIR}/index.html
                     COMMAND ${CMAKE_SOURCE_DIR}/web/build.sh ${PHONG_WEB_DIR}
                     DEPENDS ${web_inputs} COMMENT "Building the browser viewer (emscripten)" USES_TERMINAL VERBATIM)
  add_custom_target(phong_web ALL DEPENDS ${PHONG_WEB_DIR}/index.html)
endif()

if(PHONG_TESTS)
  # tests/viewer: the desktop window under Xvfb; tests/web: the page in headless chromium.
  foreach(kind viewer web)
    file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${kind}/*_test.cpp)
    add_executable(phong_${kind}_page_test ${tests})
    target_link_libraries(phong_${kind}_page_test PRIVATE phong_image phong_testing phong_test_flags GTest::gtest_main)
    target_compile_definitions(phong_${kind}_page_test PRIVATE PHONG_WEB_DIR="${PHONG_WEB_DIR}")
    add_dependencies(phong_${kind}_page_test phong)
    gtest_discover_tests(phong_${kind}_page_test WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
                         PROPERTIES LABELS viewer DISCOVERY_TIMEOUT 60)
  endforeach()
endif()
