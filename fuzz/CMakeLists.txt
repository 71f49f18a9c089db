# SPDX-License-Identifier: Apache-2.0
# fuzz/: libFuzzer targets for the inputs Clay reads (docs/reliability.md). Configured by
# scripts/fuzz.sh with clang and -DCLAY_FUZZ=ON, which builds the libraries they link with
# -fsanitize=address,undefined and -fsanitize=fuzzer-no-link. Without CLAY_FUZZ, the same
# targets are linked with replay_main.cpp into clay_replay_* and the suite replays the
# committed corpus, the seeds and the reproducers through them (tests fuzz.replay.*).
set(clay_fuzz_model_parser_LIBS clay_core)
set(clay_fuzz_anim_parser_LIBS clay_anim)
set(clay_fuzz_motion_cache_LIBS clay_anim)
set(clay_fuzz_vdb_frame_LIBS clay_vdb)
# The seeds of each target (fuzz/seeds.txt, which scripts/fuzz.sh reads too).
set(src ${PROJECT_SOURCE_DIR})
file(STRINGS ${src}/fuzz/seeds.txt seed_lines REGEX "^[a-z_]+ ")
foreach(line IN LISTS seed_lines)
  string(REGEX REPLACE "^([a-z_]+) +(.*)$" "\\1;\\2" pair "${line}")
  list(GET pair 0 target)
  list(GET pair 1 pattern)
  file(GLOB matched ${src}/${pattern})
  list(APPEND clay_fuzz_${target}_SEEDS ${matched})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${src}/fuzz/seeds.txt)

foreach(target model_parser anim_parser motion_cache vdb_frame)
  if(CLAY_FUZZ)
    set(exe clay_fuzz_${target})
    add_executable(${exe} ${target}_fuzz.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(exe clay_replay_${target})
    add_executable(${exe} ${target}_fuzz.cpp replay_main.cpp)
    set(corpus ${src}/fuzz/corpus/${target})
    set(inputs ${clay_fuzz_${target}_SEEDS})
    if(EXISTS ${corpus})
      list(APPEND inputs ${corpus})
    endif()
    add_test(NAME fuzz.replay.${target} COMMAND ${exe} ${inputs})
    set_tests_properties(fuzz.replay.${target} PROPERTIES TIMEOUT 600)
  endif()
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${exe} PRIVATE ${clay_fuzz_${target}_LIBS})
  target_compile_definitions(${exe} PRIVATE CLAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
