phong_folder(soft phong_scene Threads::Threads)
# The 8-wide fragment shader; fragment_stage.cpp dispatches to it at run time (avx2Available).
set_source_files_properties(fragment_stage_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=fast")
# The 8-lane sampler the AVX2 fragment shader calls (exact: no float expression to fuse).
set_source_files_properties(sampler_avx2.cpp rasterizer_avx2.cpp setup_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
# The vertex shader 8 vertices at a time: FMA only where it writes one (the viewport).
set_source_files_properties(vertex_stage_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
# AVX-512 (F, DQ, BW, VL): the fragment shader 4 quads wide, fused as the AVX2 build is; the
# sampler for 4 quads (exact integer filtering, the LOD unfused as llvmpipe computes it).
# GCC 12's avx512fintrin.h initialises _mm512_undefined_ps() from itself, which -Wuninitialized
# reports at every inlined use (sqrt, conversions): off for these two files only.
set(PHONG_AVX512_FLAGS "-mavx512f;-mavx512dq;-mavx512bw;-mavx512vl;-mavx2")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND PHONG_AVX512_FLAGS "-Wno-uninitialized;-Wno-maybe-uninitialized")
endif()
set_source_files_properties(fragment_stage_avx512.cpp PROPERTIES COMPILE_OPTIONS "${PHONG_AVX512_FLAGS};-mfma;-ffp-contract=fast")
# The 4× resolve's listing also finds a quad's distinct triangles with AVX-512 CD (vpconflictd).
set_source_files_properties(resolve_avx512.cpp PROPERTIES COMPILE_OPTIONS "${PHONG_AVX512_FLAGS};-mavx512cd;-ffp-contract=off")
set_source_files_properties(sampler_avx512.cpp sampler_lanes_avx512.cpp rasterizer_avx512.cpp rasterizer_msaa_avx512.cpp setup_avx512.cpp PROPERTIES COMPILE_OPTIONS "${PHONG_AVX512_FLAGS};-ffp-contract=off")
