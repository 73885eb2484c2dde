find_package(benchmark REQUIRED)
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT benches)
  return()
endif()
add_executable(phong_microbench ${benches})
target_link_libraries(phong_microbench PRIVATE phong_soft phong_scene benchmark::benchmark_main)

# OBJ loading against Debian's tinyobjloader (scripts/install-deps.sh installs it): a program
# of its own, so that tinyobjloader is never linked into anything else.
find_package(tinyobjloader CONFIG QUIET)
if(tinyobjloader_FOUND)
  add_executable(phong_obj_load_bench ${CMAKE_CURRENT_SOURCE_DIR}/load/obj_load_bench.cpp)
  target_link_libraries(phong_obj_load_bench PRIVATE phong_scene tinyobjloader::tinyobjloader)
endif()
