# fuzz/: libFuzzer targets for the inputs Clay reads (docs/reliability.md). Configured by
# scripts/fuzz.sh with clang and -DCLAY_FUZZ=ON, which builds the libraries they link with
# -fsanitize=address,undefined and -fsanitize=fuzzer-no-link.
set(clay_fuzz_model_parser_LIBS clay_core)
set(clay_fuzz_anim_parser_LIBS clay_anim)
set(clay_fuzz_motion_cache_LIBS clay_anim)
set(clay_fuzz_vdb_frame_LIBS clay_vdb)
foreach(target model_parser anim_parser motion_cache vdb_frame)
  add_executable(clay_fuzz_${target} ${target}_fuzz.cpp)
  target_include_directories(clay_fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(clay_fuzz_${target} PRIVATE ${clay_fuzz_${target}_LIBS})
  target_compile_definitions(clay_fuzz_${target} PRIVATE CLAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(clay_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
