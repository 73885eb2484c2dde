# The minimal OpenGL ES 3.0 program `phong bench --backends baseline` measures (built with
# every configuration, unlike the Google Benchmark micro-benchmarks of bench/).
add_library(phong_baseline STATIC ${CMAKE_CURRENT_SOURCE_DIR}/baseline_gles.cpp)
target_include_directories(phong_baseline PUBLIC ${CMAKE_SOURCE_DIR}/bench)
target_link_libraries(phong_baseline PUBLIC phong_gl)
