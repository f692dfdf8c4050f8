find_package(benchmark REQUIRED)

add_executable(bench_collision collision_bench.cpp)
target_link_libraries(bench_collision PRIVATE autodrive::autodrive benchmark::benchmark $<BUILD_INTERFACE:autodrive_build_flags>)
target_compile_definitions(bench_collision PRIVATE AUTODRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(AUTODRIVE_BUILD_TESTS)
  # Smoke run: the benchmark binary works (no timing is asserted in tests).
  add_test(NAME bench.collision_smoke COMMAND bench_collision --benchmark_min_time=0.001)
  set_tests_properties(bench.collision_smoke PROPERTIES LABELS "bench")
endif()
