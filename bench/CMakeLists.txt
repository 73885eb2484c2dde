find_package(benchmark REQUIRED)
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(phong_microbench ${benches})
target_link_libraries(phong_microbench PRIVATE phong_soft phong_scene benchmark::benchmark_main)
