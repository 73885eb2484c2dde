# A program that uses the installed phong package:
#   cmake -S examples/cpp -B build/example -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build/example
cmake_minimum_required(VERSION 3.20)
project(phong_example LANGUAGES CXX)

find_package(phong 0.2 REQUIRED)
add_executable(render_scene render_scene.cpp)
target_link_libraries(render_scene PRIVATE phong::phong)
