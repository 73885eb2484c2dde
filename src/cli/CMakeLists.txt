phong_folder(cli phong_gl phong_soft phong_scene phong_image CLI11::CLI11)
add_executable(phong ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(phong PRIVATE phong_cli)
set_target_properties(phong PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
