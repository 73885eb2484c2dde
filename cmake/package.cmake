# The installable package (DESIGN.md §8): one shared library libphong.so (SONAME libphong.so.0.2)
# made of the folder libraries' objects, its CMake package (find_package(phong 0.2) →
# phong::phong), phong.pc, the public headers, the `phong` program and its man page.
#
# The folder libraries stay static (the program, tests and benchmarks link them as before),
# compiled as position-independent code so that the same objects also make the shared library.
# The installed `phong` program is self-contained (linked statically against the folders, like
# the one in the build tree): it runs wherever it is copied, and the library can be replaced
# without touching it. The Python module links the shared library.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PHONG_LIBRARY_FOLDERS phong_image phong_scene phong_gl phong_soft phong_library phong_batch)
foreach(folder IN LISTS PHONG_LIBRARY_FOLDERS)
  # -fno-semantic-interposition: -fPIC alone would stop GCC inlining the folders' own global
  # functions into each other (they could be interposed), slowing the soft pipeline.
  set_target_properties(${folder} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${folder} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
endforeach()

# include/phong/version.hpp, generated from project(VERSION).
configure_file(${CMAKE_SOURCE_DIR}/cmake/version.hpp.in ${CMAKE_BINARY_DIR}/include/phong/version.hpp @ONLY)

add_library(phong_shared SHARED)
add_library(phong::phong ALIAS phong_shared)
foreach(folder IN LISTS PHONG_LIBRARY_FOLDERS)
  target_sources(phong_shared PRIVATE $<TARGET_OBJECTS:${folder}>)
endforeach()
# The folders' own link dependencies (libpng, EGL, ...) and include paths, privately: their
# objects are all in the library already, so the linker takes nothing more from the archives.
target_link_libraries(phong_shared PRIVATE ${PHONG_LIBRARY_FOLDERS} PUBLIC glm::glm)
target_include_directories(phong_shared PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
                                               $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(phong_shared PUBLIC cxx_std_20)
set_target_properties(phong_shared PROPERTIES OUTPUT_NAME phong EXPORT_NAME phong
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# The man page, from `phong --help` (help2man); the build goes on without it where it is missing.
# Not in sanitizer builds, where running the program at build time would need ASAN_OPTIONS.
find_program(PHONG_HELP2MAN help2man)
if(PHONG_HELP2MAN AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(PHONG_MAN_PAGE ${CMAKE_BINARY_DIR}/man/phong.1)
  add_custom_command(OUTPUT ${PHONG_MAN_PAGE}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
                     COMMAND ${PHONG_HELP2MAN} --no-info --no-discard-stderr
                             --name "render lit, textured meshes with the Phong lighting model"
                             --output ${PHONG_MAN_PAGE} $<TARGET_FILE:phong>
                     DEPENDS phong COMMENT "Writing the man page phong.1" VERBATIM)
  add_custom_target(phong_man ALL DEPENDS ${PHONG_MAN_PAGE})
  install(FILES ${PHONG_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "phong: help2man not found, no man page (scripts/install-deps.sh installs it)")
endif()

install(TARGETS phong RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS phong_shared EXPORT phongTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/phong ${CMAKE_BINARY_DIR}/include/phong
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
set(PHONG_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/phong)
install(EXPORT phongTargets NAMESPACE phong:: DESTINATION ${PHONG_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/phongConfig.cmake.in ${CMAKE_BINARY_DIR}/phongConfig.cmake
                              INSTALL_DESTINATION ${PHONG_CMAKE_DIR})
# 0.x: a minor release may change the API, so 0.2 accepts only 0.2.*.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/phongConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/phongConfig.cmake ${CMAKE_BINARY_DIR}/phongConfigVersion.cmake
        DESTINATION ${PHONG_CMAKE_DIR})
# pkg-config: `pkg-config --cflags --libs phong` (glm is header-only and found through glm.pc).
# The prefix is the .pc file's own place (${pcfiledir}), so `cmake --install --prefix` anywhere works.
file(RELATIVE_PATH PHONG_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(${CMAKE_SOURCE_DIR}/cmake/phong.pc.in ${CMAKE_BINARY_DIR}/phong.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/phong.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
