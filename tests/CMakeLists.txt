# Test support shared by every test executable: image comparison with diff images, temp dirs.
file(GLOB support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(phong_testing STATIC ${support})
target_include_directories(phong_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}) # "support/..." for every test
target_link_libraries(phong_testing PUBLIC phong_image phong_scene GTest::gtest PRIVATE phong_test_flags)
target_compile_definitions(phong_testing PUBLIC PHONG_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                                                PHONG_BINARY="$<TARGET_FILE:phong>")
# support/texture_files.cpp encodes WebP through libwebp where phong_image decodes it.
target_compile_definitions(phong_testing PRIVATE PHONG_HAVE_WEBP=$<BOOL:${WEBP_FOUND}>)
# freshTempDir's folders live in the build tree: two checkouts' suites never share one.
target_compile_definitions(phong_testing PRIVATE PHONG_TEST_TMP="${CMAKE_BINARY_DIR}/test-tmp")

# End-to-end tests: the CLI, golden images, soft vs gl.
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(tests)
  add_executable(phong_integration_test ${tests})
  target_link_libraries(phong_integration_test PRIVATE phong_cli phong_testing phong_test_flags GTest::gtest_main)
  add_dependencies(phong_integration_test phong)
  gtest_discover_tests(phong_integration_test WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
                       PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)
endif()

# The library as users get it: the package installed into a temporary prefix, the examples and
# the Python module.
add_subdirectory(install)
if(PHONG_PYTHON)
  add_subdirectory(python)
endif()
