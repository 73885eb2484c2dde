phong_folder(cli phong_batch phong_library phong_gl phong_soft phong_scene phong_image phong_baseline CLI11::CLI11)
add_executable(phong ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(phong_cli PUBLIC nlohmann_json::nlohmann_json)
target_link_libraries(phong PRIVATE phong_cli)
set_target_properties(phong PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# CLI11 and nlohmann/json are header-only and heavy: parsed once, not in every command's file.
target_precompile_headers(phong_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
target_precompile_headers(phong REUSE_FROM phong_cli)
