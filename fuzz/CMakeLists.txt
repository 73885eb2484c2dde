# libFuzzer targets (clang): the `asan` preset builds the whole tree, tests included, with
# -fsanitize=fuzzer-no-link,address,undefined and links these with -fsanitize=fuzzer.
# `make fuzz FUZZ_SECONDS=60` builds only these in build/asan and runs each on its seed corpus
# in fuzz/corpus/<name>/; the test executables of the same build are `make asan-test`'s.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/: libFuzzer needs clang (use the `asan` preset)")
endif()

add_custom_target(phong_fuzzers)
# phong_fuzzer(NAME LIBS...): fuzz_NAME from fuzz_NAME.cpp, linked with LIBS.
function(phong_fuzzer name)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(phong_fuzzers fuzz_${name})
endfunction()

phong_fuzzer(obj phong_scene)
phong_fuzzer(image phong_scene phong_image)
phong_fuzzer(gltf phong_scene)
phong_fuzzer(ply phong_scene)
phong_fuzzer(stl phong_scene)
phong_fuzzer(tga phong_scene phong_image)
phong_fuzzer(bmp phong_scene phong_image)
phong_fuzzer(webp phong_scene phong_image)
phong_fuzzer(scene phong_scene)
phong_fuzzer(soft phong_soft)
# The --light grammar without the rest of the CLI (its library pulls in the viewer and GL).
phong_fuzzer(light phong_api)
target_sources(fuzz_light PRIVATE ${CMAKE_SOURCE_DIR}/src/cli/light_spec.cpp ${CMAKE_SOURCE_DIR}/src/cli/parse.cpp)

# Seed corpora of tga, bmp and webp, written at build time by the tests' own encoders
# (fuzz_seeds.cpp, tests/support/texture_files.cpp) into fuzz/seeds/NAME/; run.sh reads them
# beside fuzz/corpus/NAME/.
if(TARGET phong_testing)
  add_executable(fuzz_seeds ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_seeds.cpp)
  target_link_libraries(fuzz_seeds PRIVATE phong_testing)
  set(seeds ${CMAKE_BINARY_DIR}/fuzz/seeds)
  add_custom_command(OUTPUT ${seeds}/written COMMAND fuzz_seeds ${seeds} COMMAND ${CMAKE_COMMAND} -E touch ${seeds}/written
                     DEPENDS fuzz_seeds COMMENT "Writing the image fuzzers' seed corpora" VERBATIM)
  add_custom_target(fuzz_seed_corpora DEPENDS ${seeds}/written)
  add_dependencies(phong_fuzzers fuzz_seed_corpora)
endif()
