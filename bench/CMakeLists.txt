# Field benchmarks (Google Benchmark). Built when CLAY_BUILD_BENCH is ON; run in Release.
add_executable(clay_field_bench field_bench.cpp)
target_link_libraries(clay_field_bench PRIVATE clay_core benchmark::benchmark clay_warnings)
target_compile_definitions(clay_field_bench PRIVATE CLAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A smoke test, not a timing: the benchmark still builds, loads the Dancer and runs.
if(CLAY_BUILD_TESTS)
  add_test(NAME bench.field.runs
    COMMAND clay_field_bench --benchmark_filter=Dancer/ABC/value --benchmark_min_time=0.01)
endif()
