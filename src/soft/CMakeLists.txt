phong_folder(soft phong_scene Threads::Threads)
# The 8-wide fragment shader; fragment_stage.cpp dispatches to it at run time (avx2Available).
set_source_files_properties(fragment_stage_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=fast")
# The 8-lane sampler the AVX2 fragment shader calls (exact: no float expression to fuse).
set_source_files_properties(sampler_avx2.cpp rasterizer_avx2.cpp setup_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
# The vertex shader 8 vertices at a time: FMA only where it writes one (the viewport).
set_source_files_properties(vertex_stage_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
