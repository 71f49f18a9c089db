# SPDX-License-Identifier: Apache-2.0
# Field benchmarks (Google Benchmark). Built when CLAY_BUILD_BENCH is ON; run in Release.
add_executable(clay_field_bench field_bench.cpp)
target_link_libraries(clay_field_bench PRIVATE clay_core benchmark::benchmark clay_warnings)
target_compile_definitions(clay_field_bench PRIVATE CLAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A smoke test, not a timing: the benchmark still builds, loads the Dancer and runs.
if(CLAY_BUILD_TESTS)
  add_test(NAME bench.field.runs
    COMMAND clay_field_bench --benchmark_filter=Dancer/ABC/value --benchmark_min_time=0.01)
endif()

# Thesis Appendix B re-run on the sparse grids: naive dense vs full sparse resample vs
# incremental update (docs/benchmarks/appendix-b.md). A plain program, std::chrono timing.
add_executable(clay_appendix_b_bench appendix_b_bench.cpp)
target_link_libraries(clay_appendix_b_bench PRIVATE clay_vdb clay_anim clay_io clay_core TBB::tbb
  CLI11::CLI11 clay_warnings)

# A smoke test, not a timing: tiny sizes, and the incremental grids are checked bit for bit.
if(CLAY_BUILD_TESTS)
  add_test(NAME bench.appendix_b.runs COMMAND clay_appendix_b_bench --quick)
  set_tests_properties(bench.appendix_b.runs PROPERTIES TIMEOUT 120)
endif()

# Frames per second of the animation engine on the flesh examples (docs/benchmarks/animate.md).
add_executable(clay_animate_bench animate_bench.cpp)
target_link_libraries(clay_animate_bench PRIVATE clay_anim clay_core clay_warnings)
target_compile_definitions(clay_animate_bench PRIVATE CLAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A smoke test, not a timing: every case sets up and runs its first frames.
if(CLAY_BUILD_TESTS)
  add_test(NAME bench.animate.runs COMMAND clay_animate_bench --quick)
  set_tests_properties(bench.animate.runs PROPERTIES TIMEOUT 120)
endif()

# Meshing throughput and rays per second of the mesh method, against vdb_tool and POV-Ray
# (docs/benchmarks/render.md).
add_executable(clay_render_bench render_bench.cpp)
target_link_libraries(clay_render_bench PRIVATE clay_render clay_vdb clay_core TBB::tbb clay_warnings)
target_compile_definitions(clay_render_bench PRIVATE CLAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CLAY_BUILD_TESTS)
  add_test(NAME bench.render.runs COMMAND clay_render_bench --quick)
  set_tests_properties(bench.render.runs PROPERTIES TIMEOUT 120)
endif()

# The normal angle across contact rims with and without `contact ... smooth R`, and how far
# the blend reaches (docs/benchmarks/rim-angle.md). A measurement, not a timing.
add_executable(clay_rim_angle rim_angle.cpp)
target_link_libraries(clay_rim_angle PRIVATE clay_core clay_warnings)
target_compile_definitions(clay_rim_angle PRIVATE CLAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CLAY_BUILD_TESTS)
  add_test(NAME bench.rim_angle.runs COMMAND clay_rim_angle --quick)
  set_tests_properties(bench.rim_angle.runs PROPERTIES TIMEOUT 120)
endif()

# The lattice volume estimator of `preserve volume` against `clay volume`'s voxel volumes,
# and its cost per frame against the animation's (docs/benchmarks/volume.md).
add_executable(clay_volume_bench volume_bench.cpp)
target_link_libraries(clay_volume_bench PRIVATE clay_anim clay_vdb clay_core clay_warnings)
target_compile_definitions(clay_volume_bench PRIVATE CLAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CLAY_BUILD_TESTS)
  add_test(NAME bench.volume.runs COMMAND clay_volume_bench --quick)
  set_tests_properties(bench.volume.runs PROPERTIES TIMEOUT 120)
endif()

# What a bake costs frame by frame (motion, sums, combine, union band, writing): the update
# against --full on the Appendix B animation, the Dancer's jump with hair, and ns per
# contribution (docs/benchmarks/bake.md). A plain program, std::chrono timing.
add_executable(clay_bake_bench bake_bench.cpp)
target_link_libraries(clay_bake_bench PRIVATE clay_vdb clay_frames clay_anim clay_core TBB::tbb clay_warnings)
target_compile_definitions(clay_bake_bench PRIVATE CLAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# appendix_b_support.h's helpers are shared with clay_appendix_b_bench, which uses them all.
target_compile_options(clay_bake_bench PRIVATE -Wno-unused-function)
if(CLAY_BUILD_TESTS)
  add_test(NAME bench.bake.runs COMMAND clay_bake_bench --quick)
  set_tests_properties(bench.bake.runs PROPERTIES TIMEOUT 300)
endif()

# Scene.field against `clay field` (Python: docs/benchmarks/python.md); the smoke run needs
# the module installed in .venv (the pytest.install_module fixture).
if(TARGET clay_python)
  add_test(NAME bench.python_field.runs
    COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_field_bench.py --quick)
  set_tests_properties(bench.python_field.runs PROPERTIES FIXTURES_REQUIRED clay_module
    ENVIRONMENT "CLAY=$<TARGET_FILE:clay>")
endif()

# Clay's sampler against OpenVDB's ParticlesToLevelSet on the same spheres, side by side
# (docs/benchmarks/peer.md).
add_executable(clay_peer_bench peer_bench.cpp)
target_link_libraries(clay_peer_bench PRIVATE clay_frames clay_vdb clay_anim clay_core TBB::tbb
  clay_warnings)
target_compile_definitions(clay_peer_bench PRIVATE CLAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CLAY_BUILD_TESTS)
  add_test(NAME bench.peer.runs COMMAND clay_peer_bench --quick)
  set_tests_properties(bench.peer.runs PROPERTIES TIMEOUT 120)
endif()
