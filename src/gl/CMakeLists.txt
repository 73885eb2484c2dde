# The GLSL ES 3.00 sources in shaders/ are embedded into the binary at build time.
file(GLOB PHONG_SHADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag
     ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
# A list's semicolons would split the COMMAND into several words; $<SEMICOLON> keeps it one.
list(JOIN PHONG_SHADERS "$<SEMICOLON>" shader_list)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} "-DSHADERS=${shader_list}" -P ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${PHONG_SHADERS} ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)
set(PHONG_EXTRA_SOURCES ${embedded})
phong_folder(gl phong_scene PkgConfig::EGL PkgConfig::GLES)
